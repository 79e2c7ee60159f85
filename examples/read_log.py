#!/usr/bin/env python3
"""read_log.py - read the LCM log of a SIL run into pandas.

    make python-example                   # build/run/sil.lcm (make run first)
    make python-example LOG=path/to.lcm
    python3 examples/read_log.py LOG [--csv OUT.csv] [--channel NADIR_STATE]

By hand: `pip install lcm` (tools/python-requirements.txt pins the version),
numpy and pandas, and the nadir LCM types on the path: `make` generates them
in build/lcmgen/python (lcm-gen -p), `make install` installs them as the
package `nadir`:

    PYTHONPATH=build/lcmgen/python python3 examples/read_log.py build/run/sil.lcm

Every message of the state channel (nadir.fsw_state_t) becomes one row of a
DataFrame: scalars as columns of their own name, arrays as NAME_0, NAME_1,
... (wheels up to n_wheels), plus log_utime_us (when the log recorded the
message).  Messages of other types on the channel, and other channels, are
counted and skipped.  The script prints the table's shape, the span of
sim time, the last pointing error and the mean rates, then writes the CSV if
asked.  Exit status 0, 1 when the log holds no state at all, 2 on bad usage.
"""
import argparse
import os
import stat
import sys

import lcm
import numpy as np
import pandas as pd

import nadir


def state_row(msg, log_utime_us):
    """One fsw_state_t as a flat dict of column -> value."""
    row = {"log_utime_us": log_utime_us}
    n_wheels = int(msg.n_wheels)
    for name in msg.__slots__:
        value = getattr(msg, name)
        if isinstance(value, (list, tuple)):
            if name.startswith("wheel_"):
                value = value[:n_wheels]
            for i, v in enumerate(value):
                row["%s_%d" % (name, i)] = v
        else:
            row[name] = value
    return row


def read_states(path, channel):
    """The log's messages on channel as a DataFrame, and counts of the rest."""
    rows = []
    skipped = {"other_channel": 0, "other_type": 0}
    fingerprint = nadir.fsw_state_t._get_packed_fingerprint()
    log = lcm.EventLog(path, "r")
    try:
        for event in log:
            if event.channel != channel:
                skipped["other_channel"] += 1
                continue
            if event.data[:8] != fingerprint:
                skipped["other_type"] += 1
                continue
            msg = nadir.fsw_state_t.decode(event.data)
            rows.append(state_row(msg, event.timestamp))
    finally:
        log.close()
    return pd.DataFrame(rows), skipped


def main(argv):
    ap = argparse.ArgumentParser(description="an LCM log of nadir into pandas")
    ap.add_argument("log", help="LCM log file (e.g. build/run/sil.lcm)")
    ap.add_argument("--channel", default="NADIR_STATE", help="state channel")
    ap.add_argument("--csv", help="also write the table as CSV")
    args = ap.parse_args(argv)
    try:
        # a log is a file: a device or a FIFO (/dev/zero) would be read forever
        if not stat.S_ISREG(os.stat(args.log).st_mode):
            print("read_log.py: %s: not a regular file" % args.log, file=sys.stderr)
            return 2
        df, skipped = read_states(args.log, args.channel)
    except (IOError, OSError, ValueError) as e:
        print("read_log.py: %s: %s" % (args.log, e), file=sys.stderr)
        return 2
    if df.empty:
        print("read_log.py: no %s message in %s" % (args.channel, args.log),
              file=sys.stderr)
        return 1
    t = df["t_s"].to_numpy()
    wall_s = (df["log_utime_us"].iloc[-1] - df["log_utime_us"].iloc[0]) * 1e-6
    print("states: %d rows x %d columns (%d other channels, %d other types skipped)"
          % (df.shape[0], df.shape[1], skipped["other_channel"], skipped["other_type"]))
    print("sim time: %.3f .. %.3f s, wall span of the log %.3f s"
          % (t[0], t[-1], wall_s))
    print("state rate: %.3f Hz of sim time" % ((len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 and t[-1] > t[0] else 0.0))
    print("pointing error: first %.6f deg, last %.6f deg, max %.6f deg"
          % tuple(np.degrees(df["pointing_error_rad"].to_numpy()[[0, -1]]).tolist()
                  + [float(np.degrees(df["pointing_error_rad"].max()))]))
    w = df[["w_body_rad_s_0", "w_body_rad_s_1", "w_body_rad_s_2"]].to_numpy()
    print("body rate |w|: mean %.3e rad/s, last %.3e rad/s"
          % (float(np.linalg.norm(w, axis=1).mean()), float(np.linalg.norm(w[-1]))))
    if args.csv:
        df.to_csv(args.csv, index=False)
        print("wrote %s" % args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
