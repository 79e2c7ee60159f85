#!/usr/bin/env python3
"""bench-report.py MACHINE TIMES CGDIR - the tables of docs/performance.md
from bench/bench.c's output (TIMES: "T", "R" and "S" lines) and the
callgrind dumps of `bench --ir` (CGDIR/callgrind.out.*, one per measured
step, labelled "cfg=NAME step=K kind=KIND")."""
import glob
import re
import statistics
import sys

NAMES = {
    'attitude': 'attitude only (no wheels, no torques)',
    'attitude+wheels': '+ 4 wheels (commanded, friction)',
    'attitude+wheels+torques': '+ GG, aero, SRP, control torques, 6 surfaces',
    'orbit-point': 'orbit: point mass',
    'orbit-j2': 'orbit: J2',
    'orbit-8x8': 'orbit: EGM2008 8x8',
    'orbit-21x21': 'orbit: EGM2008 21x21',
    'orbit-36x36': 'orbit: EGM2008 36x36',
    'full': 'full coupled step',
}


def kv(line):
    return dict(p.split('=', 1) for p in line.split()[1:] if '=' in p)


def main():
    machine, times, cgdir = sys.argv[1:4]
    m = {}
    for line in open(machine):
        if line.startswith('M '):
            m.update(kv(line))
    rows, sweeps, timer, bykind = [], [], None, {}
    for line in open(times):
        if line.startswith('T '):
            timer = kv(line)
        elif line.startswith('R '):
            rows.append(kv(line))
        elif line.startswith('S '):
            sweeps.append(kv(line))
        elif line.startswith('K '):
            d = kv(line)
            bykind.setdefault(d['cfg'], {})[d['kind']] = d
    ir = {}
    for f in glob.glob(cgdir + '/callgrind.out.*'):
        label = summary = None
        with open(f, errors='replace') as fh:
            for line in fh:
                pre = 'desc: Trigger: Client Request: '
                if line.startswith(pre):
                    label = line[len(pre):].strip()
                elif line.startswith('summary:') or line.startswith('totals:'):
                    summary = int(line.split()[1])
                    break
        if label and summary is not None and label.startswith('cfg='):
            d = kv('x ' + label)
            ir.setdefault(d['cfg'], []).append((d['kind'], int(d['step']), summary))

    print('Machine: %s, %s cores%s; %s; %s; %s.' % (
        m.get('cpu', '?').replace('_', ' '), m.get('cores', '?'),
        (' (virtual machine, %s)' % m['hypervisor'].replace('_', ' ')) if m.get('hypervisor') else '',
        m.get('kernel', '?').replace('_', ' '), m.get('compiler', '?').replace('_', ' '),
        m.get('date', '?')))
    if timer:
        print('Step 0.1 s; clock_gettime costs %s ns (included in the single-step '
              'figures, not in the mean).' % timer.get('timer_ns'))
    print()
    print('| configuration | mean ns | median ns | p99 ns | max ns | max / median '
          '| slowest step | instr. median | instr. max (kind) | instr. start |')
    print('|---|---:|---:|---:|---:|---:|---|---:|---:|---:|')
    for r in rows:
        c = r['cfg']
        med = float(r['median_ns'])
        cg = ir.get(c, [])
        plain = [s for k, _, s in cg if k == 'plain']
        steady = [(s, k) for k, _, s in cg if k != 'start']
        start = [s for k, _, s in cg if k == 'start']
        imed = statistics.median(plain) if plain else None
        imax = max(steady) if steady else None
        print('| %s | %.0f | %.0f | %.0f | %.0f | %.1f | %s | %s | %s | %s |' % (
            NAMES.get(c, c), float(r['mean_ns']), med, float(r['p99_ns']),
            float(r['max_ns']), float(r['max_ns']) / med, r['worst_kind'],
            '%d' % imed if imed is not None else '-',
            ('%d (%s, %.1fx)' % (imax[0], imax[1], imax[0] / imed)) if imax and imed else '-',
            ('%d' % start[0]) if start else '-'))
    print()
    print('Instructions by kind of step (callgrind, one hour of steps): the median '
          'plain step, and the largest step of each other kind with its ratio to '
          'that median ("node": an orbit-integrator step; "ahead": a part of the '
          'next node\'s forces, evaluated ahead; "prepare": a part of the '
          'next hourly grid point; "refresh": the hourly caches move; "start": the '
          'integrator\'s start-up by nadir_prop_start, before the loop).')
    print()
    kinds = ('node', 'ahead', 'prepare', 'refresh', 'start')
    print('| configuration | plain (median) | %s |' % ' | '.join(kinds))
    print('|---|---:|%s' % ('---:|' * len(kinds)))
    for r in rows:
        cg = ir.get(r['cfg'], [])
        plain = [s for k, _, s in cg if k == 'plain']
        if not plain:
            continue
        imed = statistics.median(plain)
        cells = []
        for kd in kinds:
            v = [s for k, _, s in cg if k == kd]
            cells.append('%d (%.1fx)' % (max(v), max(v) / imed) if v else '-')
        print('| %s | %d | %s |' % (NAMES.get(r['cfg'], r['cfg']), imed, ' | '.join(cells)))
    if bykind:
        print()
        print('Time by kind of step (the same 10^6 single steps, sorted by what they did): '
              'median ns, and in brackets its ratio to the median plain step; the 99th '
              'percentile and the maximum of each kind are the machine\'s as much as the '
              'step\'s.')
        print()
        tk = ('plain', 'node', 'ahead', 'prepare', 'refresh')
        print('| configuration | %s |' % ' | '.join(tk))
        print('|---|%s' % ('---:|' * len(tk)))
        for r in rows:
            kk = bykind.get(r['cfg'], {})
            if 'plain' not in kk:
                continue
            base = float(kk['plain']['median_ns'])
            cells = []
            for kd in tk:
                if kd in kk:
                    med = float(kk[kd]['median_ns'])
                    cells.append('%.0f (%.1fx, n %s)' % (med, med / base, kk[kd]['n'])
                                 if kd != 'plain' else '%.0f (n %s)' % (med, kk[kd]['n']))
                else:
                    cells.append('-')
            print('| %s | %s |' % (NAMES.get(r['cfg'], r['cfg']), ' | '.join(cells)))
    print()
    print('Steps that refresh the hourly caches (Earth orientation, Sun and Moon), '
          'timed: the largest of each configuration.')
    print()
    print('| configuration | refresh steps | largest refresh ns | nadir_prop_start ns | '
          'steps > 3x median | limits reached |')
    print('|---|---:|---:|---:|---:|---:|')
    for r in rows:
        print('| %s | %s | %.0f | %.0f | %s of %s | %s |' % (
            NAMES.get(r['cfg'], r['cfg']), r['refresh_n'], float(r['refresh_max_ns']),
            float(r['start_ns']), r['over3x'], r['steps'], r['limited']))
    if sweeps:
        print()
        print('Cost of the full coupled step against one parameter (mean of %s steps):'
              % sweeps[0]['steps'])
        for key, title in (('degree', 'gravity degree (= order)'),
                           ('surfaces', 'surfaces'), ('wheels', 'wheels')):
            pts = [(int(re.sub(r'.*-', '', s['cfg'])), float(s['mean_ns']))
                   for s in sweeps if s['cfg'].startswith('full-%s-' % key)]
            if not pts:
                continue
            print()
            print('| %s | %s |' % (title, ' | '.join(str(p) for p, _ in pts)))
            print('|---|%s' % ('---:|' * len(pts)))
            print('| ns per step | %s |' % ' | '.join('%.0f' % t for _, t in pts))
            subs = [s.get('substeps', '?') for s in sweeps if s['cfg'].startswith('full-%s-' % key)]
            if any(x != '1' for x in subs):
                print('| attitude sub-steps | %s |' % ' | '.join(subs))
    return 0


if __name__ == '__main__':
    sys.exit(main())
