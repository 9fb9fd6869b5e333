"""Experiment 5: row weighting of curvature invariance, translation against rotation.

CURVATURE_INVARIANCE with TotalVelocityWeight swept over 0, 0.01, 0.1 (the filter's default),
0.3 and 1 (with CurvatureWeight = LevelSetWeight = 1: the paper's equal weights of Eq. 11), on the
translation (scene 1, where the total-velocity rows are exact) and the three-ball rotation
(scene 2, where they are wrong by |omega x n|), with fairing 10 (the default) and 0. Total velocity
and rigid completion as references.

    python3 exp5_weighting.py [--weights 0,0.01,0.1,0.3,1] [--grid 48] [--frames 120]
"""
import os
import sys

import plots
import runner
import scenes

NAME = 'exp5_weighting'
TITLE = 'Experiment 5: total-velocity weight in curvature invariance'
WEIGHTS = '0,0.01,0.1,0.3,1'
QUICK_WEIGHTS = '0,0.1,1'


def _weights(args):
    return runner.floats(runner.option(args, 'weights', WEIGHTS, QUICK_WEIGHTS))


def _fairings(args):
    return runner.ints(runner.option(args, 'fairing', '10,0', '10'))
SCENE_NAMES = ['translation', 'rotation']


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--weights', help='TotalVelocityWeight values (default %s; --quick: %s)'
                   % (WEIGHTS, QUICK_WEIGHTS))
    p.add_argument('--fairing', help='fairing iterations (default 10,0; --quick: 10)')
    return p


def scene_configs(args):
    return scenes.configs(args, SCENE_NAMES)


def _runs(args):
    """(scene, fairing, weight or reference method, run)."""
    out = []
    for cfg in scene_configs(args):
        for fair in _fairings(args):
            for w in _weights(args):
                out.append((cfg['name'], fair, w, runner.make_run(
                    cfg['name'], 'curvature', cfg=cfg,
                    params=dict(TotalVelocityWeight=w, CurvatureWeight=1.0, LevelSetWeight=1.0,
                                FairingIterations=fair))))
            for m in ('total', 'rigid', 'band'):
                out.append((cfg['name'], fair, m, runner.make_run(
                    cfg['name'], m, cfg=cfg, params=dict(FairingIterations=fair))))
    return out


def runs(args):
    return [r for *_, r in _runs(args)]


def report(args, results):
    ws = _weights(args)
    fairs = _fairings(args)
    res = {(scene, fair, w): runner.get(results, run) for scene, fair, w, run in _runs(args)}
    rows, table = [], []
    keys = ws + ['total', 'rigid', 'band']
    for w in keys:
        row, cells = [w], []
        for fair in fairs:
            for scene in SCENE_NAMES:
                r = res[(scene, fair, w)]
                s = runner.summary(r)
                row += [s['mean'], s['mean_rev'], float(r['min_angle_p1'][-1]),
                        s['spread_end']]
                cells.append('%s / %s' % (runner.fmt_err(s['mean']),
                                          runner.fmt_err(s['mean_rev'])))
        rows.append(row)
        if isinstance(w, float):
            name = '%g' % w
            if w == scenes.TRACKER_DEFAULTS['TotalVelocityWeight']:
                name += ' (default)'
            if w == scenes.PAPER_WEIGHTS['TotalVelocityWeight']:
                name += ' (paper: equal weights)'
            name = 'curvature invariance, ' + name
        else:
            name = scenes.METHOD_LABEL[w]
        table.append([name] + cells)
    header = ['TotalVelocityWeight']
    theader = ['rows']
    for fair in fairs:
        for scene in SCENE_NAMES:
            header += ['%s_f%d_%s' % (scene, fair, q) for q in
                       ('mean_err', 'end_mean_err', 'min_angle_p1_end', 'edge_spread_end')]
            theader.append('%s, fairing %d' % (scene, fair))
    runner.write_csv(os.path.join(args.out, NAME + '.csv'), header, rows)

    fig, axes = plots.figure(2, 1, width=4.4, height=3.3)
    xs = [max(w, 1e-3) for w in ws]
    for ax, scene in zip(axes, SCENE_NAMES):
        for fair in fairs:
            main = fair == fairs[0]
            st = plots.method_style('curvature', label='curvature invariance, fairing %d'
                                    % fair, linestyle='-' if main else ':')
            if not main:
                st['markerfacecolor'] = 'none'
            ax.plot(xs, [runner.summary(res[(scene, fair, w)])['mean'] for w in ws], **st)
            for m in ('total', 'rigid', 'band'):
                ax.axhline(runner.summary(res[(scene, fair, m)])['mean'], color=plots.COLOR[m],
                           ls='--' if main else ':', lw=1,
                           label='%s, fairing %d' % (scenes.METHOD_LABEL[m], fair))
        ax.axvline(scenes.TRACKER_DEFAULTS['TotalVelocityWeight'], color='k', lw=0.6, ls=':')
        ax.set_xscale('log')
        ax.set_yscale('log')
        ax.set_xlabel('TotalVelocityWeight (0 plotted at 1e-3; dotted: default)')
        ax.set_ylabel('mean vertex error over frames (% sigma)')
        ax.set_title(scene, fontsize=10)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=6)
    files = [plots.save(fig, os.path.join(args.out, NAME + '.png'))]
    cfgs = scene_configs(args)
    md = ['## ' + TITLE, '',
          'CurvatureWeight = LevelSetWeight = 1; %s. Mean vertex error in %% sigma, mean over all '
          'frames / at the end, for each scene and fairing count.' % (
              '; '.join('%s %g rev x %d frames/rev, grid %d' % (c['name'], c['revolutions'],
                                                              c['frames'], c['grid'])
                        for c in cfgs)), '',
          runner.markdown_table(theader, table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
