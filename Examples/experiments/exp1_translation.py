"""Experiment 1 (paper Fig. 2): one ball translating; the four methods, with and without fairing.

Error against the exact translation, and mesh quality over time: minimum triangle angle (and its
1st percentile over the triangles) and the edge-length spread (std/mean of the edge lengths).

    python3 exp1_translation.py [--grid 48] [--frames 120] [--revolutions 2] [--fairing 10,0]
"""
import os
import sys

import numpy as np

import plots
import runner
import scenes

NAME = 'exp1_translation'
TITLE = 'Experiment 1: translation of one ball (paper Fig. 2)'


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--fairing', default='10,0', help='fairing iterations (default %(default)s)')
    return p


def scene_configs(args):
    return scenes.configs(args, ['translation'])


def _runs(args):
    cfg = scene_configs(args)[0]
    out = []
    for fair in runner.ints(args.fairing):
        for m in runner.methods(args):
            pvd = os.path.join(args.out, NAME, 'fairing%d_%s' % (fair, m))
            out.append((fair, m, runner.make_run('translation', m, cfg=cfg,
                                                 params=dict(FairingIterations=fair),
                                                 pvd=pvd, pvd_every=10)))
    return out


def runs(args):
    return [r for _, _, r in _runs(args)]


def report(args, results):
    folder = runner.folder(args, NAME)
    rows, table = [], []
    series = {}
    for (fair, m), r, s in runner.summarised(results, _runs(args)):
        series[(fair, m)] = r
        rows.append([m, fair, r['n_vertices'], s['mean'], s['max'], s['mean_rev'], s['max_rev'],
                     float(r['min_angle'][0]), s['min_angle'], float(r['min_angle_p1'][0]),
                     float(r['min_angle_p1'][-1]), s['spread_0'], s['spread_end'], s['ms']])
        table.append([scenes.METHOD_LABEL[m], fair, runner.fmt_err(s['mean']),
                      runner.fmt_err(s['max']), runner.fmt_err(s['mean_rev']),
                      '%.1f / %.1f' % (r['min_angle_p1'][0], r['min_angle_p1'][-1]),
                      '%.2f' % s['min_angle'],
                      '%.3f / %.3f' % (s['spread_0'], s['spread_end'])])
    runner.write_csv(os.path.join(folder, 'translation.csv'),
                     ['method', 'fairing', 'vertices', 'mean_err', 'max_err', 'end_mean_err',
                      'end_max_err', 'min_angle_start', 'min_angle_min', 'min_angle_p1_start',
                      'min_angle_p1_end', 'edge_spread_start', 'edge_spread_end', 'ms_per_step'],
                     rows)
    any_r = next(iter(series.values()))
    t = any_r['times']
    keys = list(series)
    header = ['t'] + ['%s_f%d_%s' % (q, f, m) for f, m in keys
                      for q in ('mean_err', 'min_angle_p1', 'edge_spread')]
    cols = [t] + [series[k][q] for k in keys for q in ('mean_err', 'min_angle_p1', 'edge_spread')]
    runner.write_csv(os.path.join(folder, 'translation_series.csv'), header,
                     np.column_stack(cols).tolist())

    fig, axes = plots.figure(3, 1, width=4.2, height=3.2)
    for (fair, m), r in series.items():
        style = plots.method_style(m, markevery=max(1, len(t) // 8),
                                   linestyle='-' if fair == max(runner.ints(args.fairing))
                                   else ':')
        if fair != max(runner.ints(args.fairing)):
            style['label'] = None
        axes[0].plot(t[1:], np.maximum(r['mean_err'][1:], 1e-6), **style)
        axes[1].plot(t, r['min_angle_p1'], **style)
        axes[2].plot(t, r['edge_spread'], **style)
    axes[0].set_yscale('log')
    axes[0].set_ylabel('mean vertex error (% sigma)')
    axes[1].set_ylabel('min angle, 1st percentile (deg)')
    axes[2].set_ylabel('edge length std / mean')
    for ax in axes:
        ax.set_xlabel('time (periods; ball moves %.2g sigma each)' % scenes.TRANSLATION_SPEED)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, title='solid: fairing %d, dotted: %s' % (
        max(runner.ints(args.fairing)), ','.join(str(f) for f in runner.ints(args.fairing)
                                                  if f != max(runner.ints(args.fairing)))),
        title_fontsize=7)
    plot = plots.save(fig, os.path.join(args.out, NAME + '.png'))
    files = [plot]

    if not args.no_render:
        import render
        fmin = min(runner.ints(args.fairing))
        chosen = [series[(fmin, m)] for m in runner.methods(args)]
        panels, lut = render.error_panels(chosen, ['%s, fairing %d' % (scenes.METHOD_LABEL[m],
                                                                       fmin)
                                                   for m in runner.methods(args)], 20.0)
        first = chosen[0]
        panels.insert(0, dict(poly=render.polydata(first['initial'], first['initial_tris']),
                              title='initial', edges=True))
        cam = render.camera_for(render.bounds_of(first['initial'], first['final']),
                                azimuth=-20, elevation=20, zoom=1.0)
        files.append(render.render_panels(panels, os.path.join(args.out, NAME + '_render.png'),
                                          panel_size=(260, 230), camera=cam,
                                          scalar_bar=dict(lut=lut, title='error\n% sigma'),
                                          title_size=13))
    cfg = scene_configs(args)[0]
    md = ['## ' + TITLE, '',
          'Scene `translation`, %g periods x %d frames, grid %d (%d vertices); errors in %% of '
          'sigma: mean over all frames, max (per-frame max vertex error, averaged over frames), '
          'and the mean at the end (t = %g). Min angle: 1st percentile of the triangles\' '
          'smallest angle, start / end, and the smallest angle of any triangle in any frame '
          '(Flying Edges slivers start near 0). Edge spread: std/mean of the edge lengths, '
          'start / end.' % (cfg['revolutions'], cfg['frames'], cfg['grid'],
                            any_r['n_vertices'], t[-1]), '',
          runner.markdown_table(['method', 'fairing', 'mean', 'max', 'end', 'min angle p1',
                                 'min angle', 'edge spread'], table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
