"""Experiment 7: convergence on the three-ball rotation as the grid spacing and the frame step are
halved twice.

A quarter revolution (the cost of the finest grid: about 12 000 vertices). Three refinement paths:
space (grid 25, 49, 97 points along the longest side, i.e. h, h/2, h/4, at the finest frame step),
time (40, 80, 160 frames per revolution on the finest grid) and both together. The measured order
is log2(e_coarse / e_fine) of the mean vertex error over all frames. Default fairing and no
fairing.

    python3 exp7_convergence.py [--grids 25,49,97] [--frame-steps 40,80,160] [--revolutions 0.25]
"""
import math
import os
import sys

import plots
import runner
import scenes

NAME = 'exp7_convergence'
TITLE = 'Experiment 7: convergence under grid and frame-step refinement'


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--grids', default='25,49,97', help='default %(default)s')
    p.add_argument('--frame-steps', default='40,80,160', help='frames per revolution, '
                   'default %(default)s')
    p.add_argument('--fairing', help='fairing iterations, default 10,0 (--quick: 10); the '
                   'first for every path, the others for the joint path')
    p.set_defaults(revolutions=None)
    return p


def _fairings(args):
    return runner.ints(runner.option(args, 'fairing', '10,0', '10'))


def _levels(args):
    grids, frames = runner.ints(args.grids), runner.ints(args.frame_steps)
    if args.quick:
        grids, frames = [13, 25], [16, 32]
    return grids, frames


def _cfg(args, grid, frames):
    rev = args.revolutions if args.revolutions is not None else (0.25 if not args.quick
                                                                 else 0.125)
    return scenes.scene_config('rotation', grid=grid, frames=frames, revolutions=rev)


def scene_configs(args):
    grids, frames = _levels(args)
    return [_cfg(args, grids[-1], frames[-1])]


def _paths(args):
    """{(path, fairing): [(grid, frames), ...]} from coarse to fine."""
    grids, frames = _levels(args)
    fair = _fairings(args)
    paths = {('space', fair[0]): [(g, frames[-1]) for g in grids],
             ('time', fair[0]): [(grids[-1], f) for f in frames]}
    for f in fair:
        paths[('joint', f)] = list(zip(grids, frames))
    return paths


def _run(args, grid, frames, m, fairing):
    return runner.make_run('rotation', m, cfg=_cfg(args, grid, frames),
                           params=dict(FairingIterations=fairing))


def runs(args):
    out = []
    for (path, fairing), levels in _paths(args).items():
        for g, f in levels:
            for m in runner.methods(args):
                out.append(_run(args, g, f, m, fairing))
    return out


def report(args, results):
    ms = runner.methods(args)
    rows, table = [], []
    fig, axes = plots.figure(3, 1, width=3.9, height=3.3)
    ax_of = {'space': axes[0], 'time': axes[1], 'joint': axes[2]}
    orders = {}
    for (path, fairing), levels in _paths(args).items():
        for m in ms:
            errs, verts, hs = [], [], []
            for g, f in levels:
                r = runner.get(results, _run(args, g, f, m, fairing))
                errs.append(runner.summary(r)['mean'])
                verts.append(r['n_vertices'])
                hs.append(r['spacing'] if path != 'time' else 1.0 / f)
            order = [math.log2(errs[i] / errs[i + 1]) if errs[i + 1] > 0 else float('nan')
                     for i in range(len(errs) - 1)]
            orders[(path, fairing, m)] = order
            for (g, f), e, v, h in zip(levels, errs, verts, hs):
                rows.append([path, fairing, m, g, f, v, h, e])
            table.append(['%s, fairing %d' % (path, fairing), scenes.METHOD_LABEL[m]] +
                         [runner.fmt_err(e) for e in errs] + ['%.2f' % o for o in order])
            ax = ax_of[path]
            main = fairing == _fairings(args)[0]
            st = plots.method_style(m, linestyle='-' if main else ':')
            if not main:
                st['label'] = None
                st['markerfacecolor'] = 'none'
            ax.plot(hs, errs, **st)
            ax.set_xscale('log')
            ax.set_xticks(hs)
            ax.set_xticklabels(['%.3g' % h for h in hs], fontsize=8)
            ax.minorticks_off()
    runner.write_csv(os.path.join(args.out, NAME + '.csv'),
                     ['path', 'fairing', 'method', 'grid', 'frames_per_rev', 'vertices',
                      'h_or_dt', 'mean_err'], rows)
    axes[0].set_xlabel('grid spacing h (sigma)')
    axes[1].set_xlabel('frame step (revolutions)')
    axes[2].set_xlabel('grid spacing h (frame step halved with it)')
    titles = {'space': 'space (finest frame step)', 'time': 'time (finest grid)',
              'joint': 'both (dotted: fairing %s)' % ','.join(str(f) for f in
                                                            _fairings(args)[1:])}
    for path, ax in ax_of.items():
        ax.set_yscale('log')
        ax.set_title(titles[path], fontsize=9)
        ax.set_ylabel('mean vertex error (% sigma)')
        ax.grid(alpha=0.3, which='both')
    axes[0].legend(fontsize=7)
    files = [plots.save(fig, os.path.join(args.out, NAME + '.png'))]
    grids, frames = _levels(args)
    cfg = scene_configs(args)[0]
    md = ['## ' + TITLE, '',
          'Scene `rotation`, %g revolution. Levels coarse to fine: space = grid %s at %d '
          'frames/rev; time = %s frames/rev on grid %d; joint = (grid, frames/rev) %s. Mean '
          'vertex error over all frames (%% sigma) per level, then the measured orders '
          'log2(e_coarse/e_fine).' % (
              cfg['revolutions'], ', '.join(map(str, grids)), frames[-1],
              ', '.join(map(str, frames)), grids[-1],
              ', '.join('(%d, %d)' % gf for gf in zip(grids, frames))), '',
          runner.markdown_table(['path', 'method'] + ['level %d' % i for i in
                                                      range(len(grids))] +
                                ['order %d-%d' % (i, i + 1) for i in range(len(grids) - 1)],
                                table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files, orders=orders)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
