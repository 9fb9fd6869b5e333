"""Run every experiment of the paper's Section 4 and past it; tables, plots, renderings and .pvd
series in one folder.

    /usr/bin/python3 Examples/experiments/run_all.py --out out/experiments [--jobs 2] [--quick]
        [--only exp2_rotation,exp7_convergence] [--no-render]

Needs PYTHONPATH=<build>/lib/python3.11/site-packages (the surfacetracking package). VTK renders
need an X server: without DISPLAY the script re-executes itself under `xvfb-run -a`. Runs shared by
several experiments are tracked once; independent runs go to --jobs processes (one thread each);
the timing runs (experiment 8) run alone at the end. Writes OUT/report.md (every table, the
parameters, the machine), OUT/<experiment>.md/.csv/.png, OUT/<experiment>/... (series, .pvd).
Each experiment is also a script of its own (e.g. exp3_fairing.py --help) writing the same files.
Full size: experiments 1-8 about 10 minutes with --jobs 2 on 2 cores (measured 10.1 min at
bc0a6f0); experiment 9 generates the fluid scenes on its first run (Examples/fluids, minutes each)
and tracks 30 runs on them (see RESULTS.md); --quick: seconds (numbers not meaningful).
"""
import argparse
import datetime
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import attributes  # noqa: E402
import exp1_translation  # noqa: E402
import exp2_rotation  # noqa: E402
import exp3_fairing  # noqa: E402
import exp4_orbit  # noqa: E402
import exp5_weighting  # noqa: E402
import exp6_adaptive  # noqa: E402
import exp7_convergence  # noqa: E402
import exp8_timing  # noqa: E402
import exp9_fluid  # noqa: E402
import runner  # noqa: E402
import scenes  # noqa: E402

MODULES = [exp1_translation, exp2_rotation, exp3_fairing, exp4_orbit, exp5_weighting,
           exp6_adaptive, exp7_convergence, exp8_timing, attributes, exp9_fluid]


def machine():
    lines = []
    try:
        info = subprocess.run(['lscpu'], capture_output=True, text=True).stdout
        keep = ('Model name', 'CPU(s):', 'Thread(s) per core', 'Core(s) per socket',
                'Hypervisor vendor', 'L2 cache', 'L3 cache')
        lines += [ln.strip() for ln in info.splitlines() if ln.startswith(keep)]
    except OSError:
        pass
    try:
        with open('/proc/meminfo') as f:
            lines.append(f.readline().strip())
    except OSError:
        pass
    from vtkmodules.vtkCommonCore import vtkVersion
    lines.append('Python %s, VTK %s, %s' % (platform.python_version(),
                                            vtkVersion.GetVTKVersion(), platform.platform()))
    return lines


def git_state():
    root = os.path.dirname(os.path.dirname(HERE))
    try:
        head = subprocess.run(['git', '-C', root, 'rev-parse', '--short', 'HEAD'],
                              capture_output=True, text=True).stdout.strip()
        dirty = subprocess.run(['git', '-C', root, 'status', '--porcelain', 'Filters'],
                               capture_output=True, text=True).stdout.strip()
        return head + (' (Filters/ modified)' if dirty else '')
    except OSError:
        return '?'


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--out', default='out/experiments')
    p.add_argument('--quick', action='store_true')
    p.add_argument('--jobs', type=int, default=2)
    p.add_argument('--only', default='', help='comma-separated experiment names (%s)'
                   % ','.join(m.NAME for m in MODULES))
    p.add_argument('--no-render', action='store_true')
    args = p.parse_args(argv)
    if not args.no_render:
        import render
        if render.ensure_display() is False:
            args.no_render = True
    chosen = [m for m in MODULES if not args.only or m.NAME in args.only.split(',')]
    if not chosen:
        sys.exit('no experiment matches --only %s' % args.only)
    os.makedirs(args.out, exist_ok=True)
    common = ['--out', args.out, '--jobs', str(args.jobs)] + \
        (['--quick'] if args.quick else []) + (['--no-render'] if args.no_render else [])
    margs = {m: m.build_parser().parse_args(common) for m in chosen}
    cfgs = {}
    for m in chosen:
        for c in m.scene_configs(margs[m]):
            cfgs.setdefault((c['name'], c['grid'], c['frames'], c['revolutions']), c)
    params = scenes.describe(cfgs=list(cfgs.values()))
    print(params, flush=True)
    started = time.time()
    load0 = os.getloadavg()
    commit = git_state()
    all_runs = [r for m in chosen for r in m.runs(margs[m])]
    results = runner.execute(all_runs, jobs=args.jobs)
    tracked = time.time() - started
    reports = []
    for m in chosen:
        print('report %s' % m.NAME, flush=True)
        rep = m.report(margs[m], results)
        reports.append((m, rep))
        with open(os.path.join(args.out, m.NAME + '.md'), 'w') as f:
            f.write(rep['markdown'] + '\n')
    elapsed = time.time() - started
    cmd = ' '.join(['/usr/bin/python3', 'Examples/experiments/run_all.py'] +
                   (argv if argv is not None else sys.argv[1:]))
    md = ['# Surface tracking experiments', '',
          'Command: `%s`  ' % cmd,
          'Date: %s; commit %s; %d distinct runs tracked in %.1f min (%d jobs), %.1f min in '
          'all; load average %.2f at the start, %.2f at the end.' % (
              datetime.datetime.now().strftime('%Y-%m-%d %H:%M'), commit, len(results),
              tracked / 60.0, args.jobs, elapsed / 60.0, load0[0], os.getloadavg()[0]), '',
          'Machine:', ''] + ['    ' + ln for ln in machine()] + \
        ['', '```', params, '```', '']
    for m, rep in reports:
        md.append(rep['markdown'])
        for f in rep['files']:
            rel = os.path.relpath(f, args.out)
            md.append('![%s](%s)' % (os.path.basename(f), rel))
        md.append('')
    path = os.path.join(args.out, 'report.md')
    with open(path, 'w') as f:
        f.write('\n'.join(md) + '\n')
    print('\n'.join(md))
    print('\nreport: %s (%.1f min)' % (path, elapsed / 60.0))
    return 0


if __name__ == '__main__':
    sys.exit(main())
