#!/usr/bin/env python3
"""check-deps.py [--root DIR] [--build DIR] - the layers of nadir point one way.

    core (include/nadir, src/core)
      <- adapter (the adapters' error convention, header only)
      <- {scenario, wheel, rwbus, clock}
      <- {cli, can, lcm}
      <- fsw
      <- sim (sim/ctrl, sim/run, sim/rw_emu)

A module may use the modules below it (the closure of LAYERS), never one
beside or above it.  Checked:
  1. every #include "..." (and <nadir/...>) of every source and header of src/, sim/ and
     examples/: the header it names is found (in the includer's directory,
     then by its path in every module, as the compiler's -I would), belongs
     to exactly one module, and that module is the includer's own or one
     below it.  The core's private headers (src/core/*.h) are the core's
     alone; the generated LCM types ("lcmtypes") are below lcm.  A name no
     module holds, or two modules hold, is an error too.
  2. with --build: every archive libnadir_<module>.a holds only objects of
     its module's sources, and every symbol it leaves undefined that
     another of our archives defines comes from a module below it.
It prints the graph it found (module -> the modules it includes; archive ->
the archives it takes symbols from) and exits 1 on any violation, each
named with file and line.
"""
import argparse
import os
import re
import subprocess
import sys

# module -> (directories, modules it may use directly)
MODULES = {
    'core':      (['include/nadir', 'src/core'], []),
    'adapter':   (['src/adapter'], ['core']),
    'scenario':  (['src/scenario'], ['core', 'adapter']),
    'wheel':     (['src/wheel'], ['core', 'adapter']),
    'rwbus':     (['src/rwbus'], ['core', 'adapter']),
    'clock':     (['src/clock'], []),
    'lcmtypes':  ([], []),  # generated from lcmtypes/*.lcm (mk/lcm.mk)
    'cli':       (['src/cli'], ['core', 'scenario']),
    'can':       (['src/can'], ['core', 'wheel', 'rwbus']),
    'lcm':       (['src/lcm'], ['core', 'adapter', 'wheel', 'lcmtypes']),
    'fsw':       (['src/fsw'], ['core', 'scenario', 'wheel', 'rwbus', 'clock',
                                'can', 'lcm', 'lcmtypes']),
    'sim':       (['sim/ctrl', 'sim/run', 'sim/rw_emu'],
                  ['core', 'scenario', 'wheel', 'rwbus', 'clock', 'cli', 'can',
                   'lcm', 'lcmtypes', 'fsw']),
    'examples':  (['examples'], ['core']),
}
ORDER = ['core', 'adapter', 'scenario', 'wheel', 'rwbus', 'clock', 'lcmtypes', 'cli',
         'can', 'lcm', 'fsw', 'sim', 'examples']
CORE_PRIVATE = 'src/core'
LCMTYPE_RE = re.compile(r'^nadir_[a-z0-9_]+_t\.h$')
INCLUDE_RE = re.compile(r'^\s*#\s*include\s+(?:"([^"]+)"|<(nadir/[^>]+)>)')


def closure(m):
    seen, todo = set(), list(MODULES[m][1])
    while todo:
        d = todo.pop()
        if d not in seen:
            seen.add(d)
            todo.extend(MODULES[d][1])
    return seen


def module_of(path):
    for m, (dirs, _) in MODULES.items():
        for d in dirs:
            if os.path.dirname(path) == d:
                return m
    return None


def sources(root):
    out = []
    for m in ORDER:
        for d in MODULES[m][0]:
            full = os.path.join(root, d)
            if not os.path.isdir(full):
                continue
            for f in sorted(os.listdir(full)):
                if f.endswith(('.c', '.h')):
                    out.append((m, d + '/' + f))
    return out


def resolve(root, includer, name):
    """The files (relative to root) an include could name."""
    here = os.path.normpath(os.path.join(os.path.dirname(includer), name))
    if os.path.isfile(os.path.join(root, here)):
        return [here]
    if name.startswith('nadir/'):
        p = 'include/' + name
        return [p] if os.path.isfile(os.path.join(root, p)) else []
    found = []
    for m in ORDER:
        for d in MODULES[m][0]:
            p = os.path.normpath(d + '/' + name)
            if os.path.isfile(os.path.join(root, p)):
                found.append(p)
    return found


def check_includes(root, errors, graph):
    n_files = n_incl = 0
    for m, path in sources(root):
        n_files += 1
        allowed = closure(m)
        with open(os.path.join(root, path), encoding='utf-8', errors='replace') as fh:
            lines = fh.read().split('\n')
        for ln, text in enumerate(lines, 1):
            mt = INCLUDE_RE.match(text)
            if not mt:
                continue
            n_incl += 1
            name = mt.group(1) or mt.group(2)
            where = '%s:%d: #include "%s"' % (path, ln, name)
            files = resolve(root, path, name)
            if not files:
                if LCMTYPE_RE.match(os.path.basename(name)) and '/' not in name:
                    target = 'lcmtypes'
                else:
                    errors.append(where + ': no module holds it')
                    continue
            elif len(set(files)) > 1:
                errors.append(where + ': ambiguous, held by ' + ', '.join(sorted(set(files))))
                continue
            else:
                target = module_of(files[0])
                if target is None:
                    errors.append(where + ': %s is in no module' % files[0])
                    continue
                if (target == 'core' and os.path.dirname(files[0]) == CORE_PRIVATE
                        and m != 'core'):
                    errors.append(where + ': %s is private to the core' % files[0])
                    continue
                if '..' in name.split('/'):
                    errors.append(where + ': a path out of its directory (use the '
                                  "module's include path)")
            if target == m:
                continue
            graph.setdefault(m, set()).add(target)
            if target not in allowed:
                errors.append(where + ': %s may not use %s (%s uses only %s)'
                              % (m, target, m, ', '.join(sorted(allowed)) or 'nothing'))
    return n_files, n_incl


def nm(args):
    r = subprocess.run(['nm'] + args, capture_output=True, text=True)
    return r.stdout if r.returncode == 0 else None


def check_archives(root, build, errors, links):
    archives = {}
    for m in ORDER:
        name = 'libnadir.a' if m == 'core' else 'libnadir_%s.a' % m
        p = os.path.join(build, name)
        if os.path.isfile(p):
            archives[m] = p
    if 'lcmtypes' not in archives and os.path.isfile(os.path.join(build, 'liblcmtypes.a')):
        archives['lcmtypes'] = os.path.join(build, 'liblcmtypes.a')
    defined, undefined = {}, {}
    for m, p in archives.items():
        members = subprocess.run(['ar', 't', p], capture_output=True, text=True).stdout.split()
        if m != 'lcmtypes':
            mine = set()
            for d in MODULES[m][0]:
                full = os.path.join(root, d)
                if os.path.isdir(full):
                    mine |= {f[:-2] + '.o' for f in os.listdir(full) if f.endswith('.c')}
            for o in members:
                if o not in mine:
                    errors.append('%s: holds %s, not a source of %s (%s)'
                                  % (os.path.basename(p), o, m, ', '.join(MODULES[m][0])))
        out = nm(['-g', '--defined-only', p]) or ''
        defined[m] = {ln.split()[-1] for ln in out.splitlines()
                      if len(ln.split()) >= 3 and ln.split()[1] not in 'Uuvw'}
        out = nm(['-u', p]) or ''
        undefined[m] = {ln.split()[-1] for ln in out.splitlines()
                        if ln.strip() and not ln.endswith(':')}
    for m in archives:
        allowed = closure(m)
        need = undefined[m] - defined[m]
        for other in archives:
            if other == m:
                continue
            used = need & defined[other]
            if not used:
                continue
            links.setdefault(m, set()).add(other)
            if other not in allowed:
                errors.append('%s: takes %s from %s (a layer it may not use)'
                              % (os.path.basename(archives[m]),
                                 ', '.join(sorted(used)[:4]), os.path.basename(archives[other])))
    return len(archives)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--root', default='.')
    ap.add_argument('--build', default=None)
    a = ap.parse_args()
    errors, graph, links = [], {}, {}
    nf, ni = check_includes(a.root, errors, graph)
    print('layers (may use):')
    for m in ORDER:
        print('  %-9s -> %s' % (m, ', '.join(s for s in ORDER if s in closure(m)) or '-'))
    print('includes found (%d files, %d #include of ours):' % (nf, ni))
    for m in ORDER:
        if m in graph:
            print('  %-9s -> %s' % (m, ', '.join(s for s in ORDER if s in graph[m])))
    if a.build:
        na = check_archives(a.root, a.build, errors, links)
        print('archives found (%d, symbols taken from):' % na)
        for m in ORDER:
            if m in links:
                print('  %-9s -> %s' % (m, ', '.join(s for s in ORDER if s in links[m])))
    for e in errors:
        print('WRONG-WAY ' + e)
    print('%d violation(s)' % len(errors))
    return 1 if errors else 0


if __name__ == '__main__':
    sys.exit(main())
