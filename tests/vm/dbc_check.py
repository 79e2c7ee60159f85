#!/usr/bin/env python3
"""dbc_check.py DBC CANDUMP_LOG DECODED - decode a candump -L log with the
DBC (cantools) and compare every signal with the codec's own decoding
(`nadir-rwbus decode` output, DECODED): the message, every signal's value,
the name of every enum value (the DBC's VAL_ tables, printed Name(value)),
and the timestamp, which decode keeps as the log gives it.  Also checks the
DBC's GenMsgCycleTime of the periodic messages (status 10 ms, housekeeping
and heartbeat 100 ms).  Prints one 'FAIL' line per mismatch and ends with
'N passed, N failed'."""
import re
import sys

import cantools


def main():
    dbc, log, decoded = sys.argv[1:4]
    db = cantools.database.load_file(dbc, strict=True)
    enum_re = re.compile(r"^([A-Za-z]+)\((\d+)\)$")
    ours = {}
    with open(decoded) as f:
        for line in f:
            parts = line.split()
            if len(parts) < 3 or parts[2] == "REJECT":
                continue
            sig, names = {}, {}
            for p in parts[3:]:
                k, v = p.split("=")
                m = enum_re.match(v)
                if m:
                    names[k] = m.group(1)
                    v = m.group(2)
                sig[k] = float(v)
            ours[int(parts[0])] = (parts[1], parts[2], sig, names)
    passed = failed = 0
    cycle = {"_Status": 10, "_HK": 100, "_Heartbeat": 100}
    n_cycle = 0
    for msg in db.messages:
        want = next((v for k, v in cycle.items() if msg.name.endswith(k)), None)
        if want is None:
            continue
        n_cycle += 1
        if msg.cycle_time != want:
            print("FAIL %s: GenMsgCycleTime %r, want %d ms" % (msg.name, msg.cycle_time, want))
            failed += 1
        else:
            passed += 1
    print("GenMsgCycleTime of %d periodic messages checked" % n_cycle)
    if n_cycle == 0:
        failed += 1
    compared = 0
    names = set()
    with open(log) as f:
        for n, line in enumerate(f, 1):
            if n not in ours:
                continue
            frame = line.split()[2]
            ident, data = frame.split("#")
            ts, name, sig, enum_names = ours[n]
            try:
                msg = db.get_message_by_frame_id(int(ident, 16))
                got = msg.decode(bytes.fromhex(data), decode_choices=False)
                got_names = msg.decode(bytes.fromhex(data), decode_choices=True)
            except Exception as e:  # noqa: BLE001 - any failure is a mismatch
                print("FAIL line %d %s: cantools: %s" % (n, frame, e))
                failed += 1
                continue
            bad = []
            if ts != line.split()[0]:
                bad.append("timestamp %s != %s" % (ts, line.split()[0]))
            for k, v in got_names.items():
                if not isinstance(v, (int, float)) and str(v) != enum_names.get(k):
                    bad.append("%s name %s != %s" % (k, enum_names.get(k), v))
            for k, v in enum_names.items():
                if str(got_names.get(k)) != v:
                    bad.append("%s name %s, cantools %s" % (k, v, got_names.get(k)))
            if msg.name != name:
                bad.append("message %s != %s" % (msg.name, name))
            if set(got) != set(sig):
                bad.append("signals %s != %s" % (sorted(got), sorted(sig)))
            for k, v in sig.items():
                g = float(got.get(k, float("nan")))
                if not abs(g - v) <= 1e-9 * max(1.0, abs(v)):
                    bad.append("%s %r != %r" % (k, g, v))
            if bad:
                print("FAIL line %d %s: %s" % (n, frame, "; ".join(bad)))
                failed += 1
            else:
                passed += 1
            compared += 1
            names.add(name)
    print("compared %d frames of %d messages (%s)" %
          (compared, len(names), " ".join(sorted(names))[:200]))
    if compared == 0:
        failed += 1
    print("%d passed, %d failed" % (passed, failed))
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
