"""Experiment 4 (paper Fig. 8/9): one ball orbiting, no fairing, error after 10, 20, 30 revolutions.

3600 frames per method at 120 frames/revolution; the grid is 32 points along the longest side
(582 vertices), which keeps a run to about a minute. The lone ball's spin is invisible in its
field, so its material is taken to translate with the centre (the scene's exact motion).

    python3 exp4_orbit.py [--revolutions 30] [--checkpoints 10,20,30] [--grid 32] [--fairing 0]
"""
import os
import sys

import numpy as np

import plots
import runner
import scenes

NAME = 'exp4_orbit'
TITLE = 'Experiment 4: one ball orbiting, no fairing (paper Fig. 8/9)'


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--checkpoints', default='10,20,30', help='revolutions (default %(default)s)')
    p.add_argument('--fairing', type=int, default=0, help='default %(default)s (the paper\'s)')
    return p


def scene_configs(args):
    return scenes.configs(args, ['orbit'])


def checkpoints(args):
    cfg = scene_configs(args)[0]
    cps = [c for c in runner.floats(args.checkpoints) if c <= cfg['revolutions'] + 1e-9]
    if not cps or args.quick:
        cps = sorted(set([cfg['revolutions'] / 3, 2 * cfg['revolutions'] / 3,
                          cfg['revolutions']]))
    return cps


def orbit_runs(args, fairing=None, adaptive=False, pvd=True):
    cfg = scene_configs(args)[0]
    fairing = args.fairing if fairing is None else fairing
    out = []
    for m in runner.methods(args):
        params = dict(FairingIterations=fairing)
        if adaptive:
            params['AdaptiveStiffness'] = True
        folder = os.path.join(args.out, NAME, m) if pvd else None
        out.append((m, runner.make_run('orbit', m, cfg=cfg, params=params, pvd=folder,
                                       pvd_every=cfg['frames'])))
    return out


def runs(args):
    return [r for _, r in orbit_runs(args)]


def report(args, results):
    cps = checkpoints(args)
    rows, table, series = [], [], {}
    for m, run in orbit_runs(args):
        r = runner.get(results, run)
        series[m] = r
        at = [runner.summary(r, rev=c)['mean_rev'] for c in cps]
        s = runner.summary(r)
        rows.append([m, r['n_vertices']] + at + [s['mean'], s['max'], s['ms']])
        table.append([scenes.METHOD_LABEL[m]] + [runner.fmt_err(v) for v in at] +
                     [runner.fmt_err(s['mean']), runner.fmt_err(s['max']),
                      '%.2f / %.2f' % (r['min_angle_p1'][0], r['min_angle_p1'][-1])])
    runner.write_csv(os.path.join(args.out, NAME + '.csv'),
                     ['method', 'vertices'] + ['mean_err_after_%g_rev' % c for c in cps] +
                     ['mean_err', 'max_err', 'ms_per_step'], rows)
    t = next(iter(series.values()))['times']
    step = max(1, len(t) // 600)
    runner.write_csv(os.path.join(args.out, NAME, 'orbit_series.csv'),
                     ['t'] + ['mean_err_' + m for m in series],
                     np.column_stack([t[::step]] + [r['mean_err'][::step]
                                                    for r in series.values()]).tolist())
    fig, axes = plots.figure(2, 1, width=4.4, height=3.3)
    for m, r in series.items():
        axes[0].plot(t[1::step], np.maximum(r['mean_err'][1::step], 1e-4), color=plots.COLOR[m],
                     lw=1)
        axes[1].plot(cps, [runner.summary(r, rev=c)['mean_rev'] for c in cps],
                     **plots.method_style(m))
    axes[0].set_title('every frame', fontsize=10)
    axes[1].set_title('after whole revolutions (paper Fig. 9)', fontsize=10)
    for ax in axes:
        ax.set_xlabel('revolutions')
        ax.set_ylabel('mean vertex error (% sigma)')
        ax.set_yscale('log')
        ax.grid(alpha=0.3)
    axes[1].legend(fontsize=7)
    files = [plots.save(fig, os.path.join(args.out, NAME + '.png'))]
    r0 = next(iter(series.values()))
    if not args.no_render:
        import exp2_rotation
        import render
        files.append(exp2_rotation.render_scene(
            series, os.path.join(args.out, NAME + '_render.png'),
            title_suffix=' (%g rev)' % t[-1], panel_size=(230, 210), vmax=20.0, zoom=1.15,
            bounds=render.bounds_of(r0['initial'])))
    cfg = scene_configs(args)[0]
    r0 = next(iter(series.values()))
    md = ['## ' + TITLE, '',
          'Scene `orbit`, %g revolutions x %d frames/rev (%d steps), grid %d (%d vertices), '
          'fairing %d. Mean vertex error in %% sigma after %s revolutions, the mean / max over '
          'all frames, and the min-angle 1st percentile (deg) start / end.' % (
              cfg['revolutions'], cfg['frames'], len(r0['times']) - 1, cfg['grid'],
              r0['n_vertices'], args.fairing, ', '.join('%g' % c for c in cps)), '',
          runner.markdown_table(['method'] + ['after %g' % c for c in cps] +
                                ['mean', 'max', 'min angle p1'], table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
