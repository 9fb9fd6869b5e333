"""Experiment 8: milliseconds per step per method, beside the paper's 32 ms (total velocity) and
73 ms (curvature invariance with 10 fairing iterations, 30 ms of it fairing; 3.2 GHz Core i7, mesh
size not stated).

The three-ball rotation, a quarter revolution (30 steps at 120 frames/rev), grids 48 and 64, fairing
10 and 0, one thread (and two threads on the finest grid). The timing runs run alone, one after
the other. A step includes sampling the metaball field for the new frame (the tracker pulls it);
the sampling alone is timed separately and subtracted in the "tracker" column.

    python3 exp8_timing.py [--grids 48,64] [--fairing 10,0] [--threads 2]
"""
import os
import sys
import time

import numpy as np

import plots
import runner
import scenes

NAME = 'exp8_timing'
TITLE = 'Experiment 8: time per step'
PAPER_MS = {'total': 32.0, 'curvature': 73.0}


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--grids', default='48,64', help='default %(default)s')
    p.add_argument('--fairing', default='10,0', help='default %(default)s')
    p.add_argument('--threads', type=int, default=2,
                   help='also time the finest grid with this many threads (1: no)')
    return p


def _cfg(args, grid):
    rev = args.revolutions if args.revolutions is not None else (0.25 if not args.quick
                                                                 else 0.125)
    grid = grid if not args.quick else args.grid or scenes.QUICK['grid']
    return scenes.scene_config('rotation', grid=grid, frames=args.frames or
                               (scenes.FRAMES_PER_REVOLUTION if not args.quick else 24),
                               revolutions=rev)


def scene_configs(args):
    return [_cfg(args, g) for g in runner.ints(args.grids)]


def _runs(args):
    out = []
    grids = runner.ints(args.grids)
    if args.quick:
        grids = grids[:1]
    fairings = runner.ints(args.fairing)[:1] if args.quick else runner.ints(args.fairing)
    for g in grids:
        for fair in fairings:
            for m in runner.methods(args):
                out.append((g, fair, 1, m, runner.make_run(
                    'rotation', m, cfg=_cfg(args, g), params=dict(FairingIterations=fair),
                    exclusive=True)))
    if args.threads > 1 and not args.quick:
        g, fair = grids[-1], runner.ints(args.fairing)[0]
        for m in runner.methods(args):
            out.append((g, fair, args.threads, m, runner.make_run(
                'rotation', m, cfg=_cfg(args, g), params=dict(FairingIterations=fair),
                threads=args.threads, exclusive=True)))
    return out


def runs(args):
    return [r for *_, r in _runs(args)]


def field_ms(cfg, frames=10):
    """Mean time to sample the metaball field of one new frame, ms."""
    from vtkmodules.vtkCommonCore import vtkSMPTools
    vtkSMPTools.SetBackend('Sequential')
    pipe = scenes.Pipeline(cfg)
    times = pipe.times()
    pipe.field.UpdateTimeStep(times[0])
    t0 = time.perf_counter()
    for t in times[1:frames + 1]:
        pipe.field.UpdateTimeStep(t)
    return 1000.0 * (time.perf_counter() - t0) / min(frames, len(times) - 1)


def report(args, results):
    rows, table = [], []
    fms, grid_name = {}, {}
    by = {}
    for g, fair, th, m, run in _runs(args):
        r = runner.get(results, run)
        if g not in fms:
            fms[g] = field_ms(_cfg(args, g))
            grid_name[g] = 'x'.join(map(str, r['dims']))
        ms = float(np.mean(r['step_ms'][1:]))
        by[(g, fair, th, m)] = (r, ms)
    for (g, fair, th, m), (r, ms) in by.items():
        fairing_ms = ms - by[(g, 0, 1, m)][1] if (fair != 0 and (g, 0, 1, m) in by
                                                 and th == 1) else float('nan')
        paper = PAPER_MS.get(m) if fair == 10 else None
        rows.append([m, g, 'x'.join(map(str, r['dims'])), r['n_vertices'], fair, th, ms,
                     ms - fms[g], fairing_ms, r['setup_s'] * 1000.0,
                     paper if paper else float('nan')])
        table.append([scenes.METHOD_LABEL[m], 'x'.join(map(str, r['dims'])), r['n_vertices'],
                      fair, th, '%.0f' % ms, '%.0f' % (ms - fms[g]),
                      '%.0f' % fairing_ms if fairing_ms == fairing_ms else '',
                      '%.0f' % paper if paper else ''])
    runner.write_csv(os.path.join(args.out, NAME + '.csv'),
                     ['method', 'grid_points', 'grid', 'vertices', 'fairing', 'threads',
                      'ms_per_step', 'ms_tracker_only', 'ms_fairing', 'ms_setup',
                      'paper_ms'], rows)
    fig, axes = plots.figure(1, 1, width=6.0, height=3.4)
    ax = axes[0]
    ms_ = runner.methods(args)
    keys = sorted(set((g, fair, th) for g, fair, th, _ in by), key=lambda k: (k[2], k[0], -k[1]))
    width = 0.8 / len(keys)
    for i, k in enumerate(keys):
        vals = [by[(k[0], k[1], k[2], m)][1] if (k[0], k[1], k[2], m) in by else 0 for m in ms_]
        ax.bar(np.arange(len(ms_)) + (i - (len(keys) - 1) / 2) * width, vals, width,
               label='grid %d, fairing %d, %d thread%s' % (k[0], k[1], k[2],
                                                           's' if k[2] > 1 else ''))
    for j, m in enumerate(ms_):
        if m in PAPER_MS:
            ax.plot([j - 0.45, j + 0.45], [PAPER_MS[m]] * 2, 'k--', lw=1.2)
    ax.plot([], [], 'k--', lw=1.2, label='paper (fairing 10)')
    ax.set_xticks(np.arange(len(ms_)))
    ax.set_xticklabels([scenes.METHOD_LABEL[m] for m in ms_], fontsize=8)
    ax.set_ylabel('ms per step')
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3, axis='y')
    files = [plots.save(fig, os.path.join(args.out, NAME + '.png'))]
    try:
        load = '%.2f %.2f %.2f' % os.getloadavg()
    except OSError:
        load = '?'
    md = ['## ' + TITLE, '',
          'Scene `rotation`, %g revolution at %d frames/rev, each run alone; ms per step '
          '(mean over the steps) including the field sampling (%s), the tracker alone, and the '
          'fairing share (fairing 10 minus fairing 0). Load average at the end: %s.' % (
              _cfg(args, 0)['revolutions'], _cfg(args, 0)['frames'],
              ', '.join('grid %s: %.1f ms' % (grid_name[g], v) for g, v in fms.items()), load),
          '',
          runner.markdown_table(['method', 'grid', 'vertices', 'fairing', 'threads', 'ms/step',
                                 'tracker', 'fairing share', 'paper'], table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
