"""Experiment 2 (paper Fig. 6): rigid rotations and a non-rigid motion, the four methods, default
tracker settings.

The paper's three balls rotating about their centre for 3 revolutions (fairing 10), and beside it
the FUSED_ROTATION (one blob) and SCREW (four unequal balls, rotation + drift along z) scenes, and
NONRIGID (the three balls under a time-varying affine map, 2 periods: they move apart and back
together at different speeds and deform; warped.py).
Errors: mean over all frames and after the whole revolutions; renderings of the initial mesh and of
each method's result (coloured by the vertex error), side by side.

    python3 exp2_rotation.py [--scenes rotation,fused_rotation,screw,nonrigid] [--grid 48] [--frames 120]
"""
import os
import sys

import numpy as np

import plots
import runner
import scenes

NAME = 'exp2_rotation'
TITLE = 'Experiment 2: rotation (paper Fig. 6), fused rotation and screw motion'
SCENE_NAMES = ['rotation', 'fused_rotation', 'screw', 'nonrigid']
ERROR_RANGE = 50.0  # colour range of the renderings, % sigma


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--scenes', default=','.join(SCENE_NAMES), help='default %(default)s')
    p.add_argument('--fairing', type=int, default=None,
                   help='fairing iterations (default: the filter\'s, %d)'
                   % scenes.TRACKER_DEFAULTS['FairingIterations'])
    return p


def scene_configs(args):
    return scenes.configs(args, [s for s in args.scenes.split(',') if s])


def _runs(args):
    params = {} if args.fairing is None else dict(FairingIterations=args.fairing)
    out = []
    for cfg in scene_configs(args):
        for m in runner.methods(args):
            pvd = os.path.join(args.out, NAME, '%s_%s' % (cfg['name'], m))
            out.append((cfg['name'], m, runner.make_run(cfg['name'], m, cfg=cfg, params=params,
                                                        pvd=pvd, pvd_every=10)))
    return out


def runs(args):
    return [r for _, _, r in _runs(args)]


def render_scene(results_by_method, path, title_suffix='', panel_size=(280, 250),
                 vmax=ERROR_RANGE, zoom=2.0, bounds=None, azimuth=-30, elevation=40):
    """Initial mesh and each method's final mesh, coloured by the vertex error (% sigma)."""
    import render
    ms = list(results_by_method)
    rs = [results_by_method[m] for m in ms]
    panels, lut = render.error_panels(rs, [scenes.METHOD_LABEL[m] + title_suffix for m in ms],
                                      vmax)
    panels.insert(0, dict(poly=render.polydata(rs[0]['initial'], rs[0]['initial_tris']),
                          title='initial', edges=True))
    cam = render.camera_for(bounds or rs[0]['bounds'], azimuth=azimuth, elevation=elevation,
                            zoom=zoom)
    return render.render_panels(panels, path, panel_size=panel_size, camera=cam,
                                scalar_bar=dict(lut=lut, title='error\n% sigma'),
                                title_size=13)


def report(args, results):
    folder = runner.folder(args, NAME)
    rows, table = [], []
    by_scene = {}
    for (scene, m), r, s in runner.summarised(results, _runs(args)):
        by_scene.setdefault(scene, {})[m] = r
        rows.append([scene, m, r['n_vertices'], 'x'.join(map(str, r['dims'])), s['mean'],
                     s['max'], s['rev'], s['mean_rev'], s['max_rev'], s['ms']])
        table.append([scene, scenes.METHOD_LABEL[m], r['n_vertices'], runner.fmt_err(s['mean']),
                      runner.fmt_err(s['max']), runner.fmt_err(s['mean_rev']),
                      runner.fmt_err(s['max_rev']), '%.0f' % s['ms']])
    runner.write_csv(os.path.join(args.out, NAME + '.csv'),
                     ['scene', 'method', 'vertices', 'grid', 'mean_err', 'max_err', 'end_time',
                      'end_mean_err', 'end_max_err', 'ms_per_step'], rows)
    for scene, rs in by_scene.items():
        t = next(iter(rs.values()))['times']
        runner.write_csv(os.path.join(folder, '%s_series.csv' % scene),
                         ['t'] + ['mean_err_' + m for m in rs] + ['max_err_' + m for m in rs],
                         np.column_stack([t] + [r['mean_err'] for r in rs.values()] +
                                         [r['max_err'] for r in rs.values()]).tolist())

    fig, axes = plots.figure(len(by_scene), 1, width=4.2, height=3.3)
    for ax, (scene, rs) in zip(axes, by_scene.items()):
        for m, r in rs.items():
            t = r['times']
            ax.plot(t[1:], np.maximum(r['mean_err'][1:], 1e-4),
                    **plots.method_style(m, markevery=max(1, len(t) // 12)))
        ax.set_yscale('log')
        ax.set_title(scene, fontsize=10)
        ax.set_xlabel('periods of A(t)' if scene == 'nonrigid' else 'revolutions')
        ax.set_ylabel('mean vertex error (% sigma)')
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    files = [plots.save(fig, os.path.join(args.out, NAME + '.png'))]
    if not args.no_render:
        for scene, rs in by_scene.items():
            files.append(render_scene(rs, os.path.join(args.out, '%s_%s.png' % (NAME, scene))))
    cfgs = scene_configs(args)
    md = ['## ' + TITLE, '',
          'Default tracker settings (fairing %d, TotalVelocityWeight %g); %s. Errors in %% of '
          'sigma: **mean** = mean vertex error averaged over all frames, **max** = per-frame max '
          'vertex error averaged over all frames, **end** = mean / max after the last whole '
          'revolution (the paper\'s measure; the ideal mesh is back at its start).' % (
              scenes.TRACKER_DEFAULTS['FairingIterations'] if args.fairing is None
              else args.fairing, scenes.TRACKER_DEFAULTS['TotalVelocityWeight'],
              '; '.join('%s %g rev x %d frames/rev, grid %d' % (c['name'], c['revolutions'],
                                                              c['frames'], c['grid'])
                        for c in cfgs)), '',
          runner.markdown_table(['scene', 'method', 'vertices', 'mean', 'max', 'end mean',
                                 'end max', 'ms/step'], table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
