"""Experiment 9: real SPH fluids (the paper's Fig. 10 situation and past it), measured against
the particles.

Scenes from SPlisHSPlasH (Examples/fluids/make_sph_scenes.py, generated into --cache on first
use, minutes each): a dam break in a closed box, a viscous fluid flowing down four steps, a drop
falling into a pool; --quick uses the committed tiny dam break (Testing/Data/Fluids/tiny, 245
particles, 1 s). Field: vtkMetaballField, radius 3 r, spacing r, threshold 0.4 (fluid.py), on
the container box (issue 11's setup) and on the automatic bounds. Every velocity method given by
name, and the ceiling (particle velocity + projection). Measures and their definitions: fluid.py.

    python3 exp9_fluid.py [--scenes dambreak,steps,drop] [--methods normal,total,curvature,rigid]
        [--bounds container,auto] [--cache out/fluids] [--out out/experiments] [--quick]
"""
import argparse
import os
import sys

import numpy as np

import fluid
import runner

NAME = 'exp9_fluid'
TITLE = 'Experiment 9: SPH fluids against the particles (labels, velocity, stopped, coverage)'
SCENES = ['dambreak', 'steps', 'drop']
METHODS = ['normal', 'total', 'curvature', 'rigid', 'band']
STYLE = {'normal': ('#7f7f7f', 'v'), 'total': ('#ff7f0e', 's'), 'curvature': ('#1f77b4', 'o'),
         'rigid': ('#2ca02c', 'D'), fluid.CEILING: ('#d62728', '*')}


def build_parser():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--out', default='out/experiments', help='output folder (default %(default)s)')
    p.add_argument('--quick', action='store_true', help='the tiny scene, container bounds: seconds')
    p.add_argument('--jobs', type=int, default=2, help='parallel runs (default %(default)s)')
    p.add_argument('--scenes', default=','.join(SCENES), help='default %(default)s')
    p.add_argument('--methods', default=','.join(METHODS),
                   help='tracker velocity methods by name (default %(default)s), each with '
                   'optional variants +remesh (Remeshing on), +topology (TopologyChange on) '
                   'and +fixed (TopologyChange off), e.g. band+remesh+topology; the ceiling is '
                   'always added')
    p.add_argument('--bounds', default=','.join(fluid.BOUNDS), help='field boxes: %s' %
                   '; '.join('%s = %s' % kv for kv in fluid.BOUNDS.items()))
    p.add_argument('--cache', default=os.path.join(fluid.ROOT, 'out', 'fluids'),
                   help='generated scenes (default %(default)s)')
    p.add_argument('--until', type=float, help='track until this time (s; default: every frame)')
    p.add_argument('--no-render', action='store_true', help='no VTK renderings')
    return p


def scene_configs(args):
    return []  # not paper scenes: the fluid scenes are described in this experiment's report


def _names(text):
    return [s.strip() for s in text.split(',') if s.strip()]


def methods(args):
    ms = _names(args.methods)
    for m in ms:
        fluid.method_id(m)  # raises on an unknown name
    return ms + [fluid.CEILING]


def default_method():
    from surfacetracking import vtkSurfaceTracker
    return vtkSurfaceTracker.GetVelocityMethodName(vtkSurfaceTracker().GetVelocityMethod())


def scenes(args):
    """[(scene name, particles.pvd)]: the tiny committed scene with --quick, else the generated
    ones (made now when missing)."""
    if args.quick:
        return [('tiny', fluid.TINY_PVD)]
    out = []
    for name in _names(args.scenes):
        fluid.make_sph_scenes.generate(name, args.cache, os.path.join(args.cache, 'venv'))
        out.append((name, os.path.join(args.cache, name, 'particles.pvd')))
    return out


def bounds_modes(args):
    return ['container'] if args.quick else _names(args.bounds)


def _runs(args):
    out = []
    render_m = default_method()
    for scene, pvd in scenes(args):
        times = [t for t, _ in fluid.particle_series.read_pvd(pvd)
                 if args.until is None or t <= args.until + 1e-9]
        cps = fluid.checkpoints(times)
        for b in bounds_modes(args):
            for m in methods(args):
                render = cps if (m in (render_m, fluid.CEILING) and b == bounds_modes(args)[0]) \
                    else ()
                out.append((scene, b, m, fluid.make_run(scene, pvd, m, b, quick=args.quick,
                                                        render_times=render, until=args.until)))
    return out


def runs(args):
    return [r for _, _, _, r in _runs(args)]


def pct(v):
    return '—' if not np.isfinite(v) else '%.0f %%' % (100.0 * v)


def num(v, fmt='%.2f'):
    return '—' if not np.isfinite(v) else fmt % v


MEASURES = [  # (series, row title, format)
    ('stopped', 'vertices stopped (Status 1 or 2)', pct),
    ('coverage', 'fresh contour covered (within 1.5 cells)', pct),
    ('labels', 'labels carried right', pct),
    ('velerr', 'velocity error (median / rms)', num),
]
QUALITY = [
    ('dist_med', 'distance to the fresh contour, median (cells)', num),
    ('dist_p95', 'distance to the fresh contour, p95 (cells)', lambda v: num(v, '%.1f')),
    ('angle_p1', 'min-angle 1st percentile (deg)', lambda v: num(v, '%.1f')),
    ('edge_ratio', 'edge length p99 / median', lambda v: num(v, '%.1f')),
    ('step_ratio', 'largest step / fastest particle\'s', num),
    ('folded', 'triangles folded over (facing against the field)', pct),
]


def scene_table(rs, measures):
    """Issue 11's layout: one row per measure and method, one column per checkpoint."""
    first = next(iter(rs.values()))
    header = ['after'] + ['%.1f s' % row['t'] for row in first['rows']]
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    for key, title, fmt in measures:
        for m, r in rs.items():
            lines.append('| %s, %s | %s |' % (title, m, ' | '.join(fmt(row[key])
                                                                for row in r['rows'])))
    return '\n'.join(lines)


def plot(by, path):
    import plots
    keys = [k for k, _, _ in MEASURES]
    fig, axes = plots.figure(len(keys), len(by), width=3.6, height=2.7)
    for i, ((scene, b), rs) in enumerate(by.items()):
        for j, (key, title, _) in enumerate(MEASURES):
            ax = axes[i * len(keys) + j]
            for m, r in rs.items():
                y = r['series'][key]
                ok = np.isfinite(y)
                color, marker = STYLE.get(m, (None, '.'))
                ax.plot(r['times'][ok], y[ok], color=color, marker=marker, markersize=3,
                        markevery=max(1, int(ok.sum()) // 10), label=m, lw=1)
            ax.set_title('%s [%s]: %s' % (scene, b, key), fontsize=8)
            ax.set_xlabel('t (s)', fontsize=8)
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=7)
    axes[0].legend(fontsize=6)
    return plots.save(fig, path)


def render_scene(rs, scene, path):
    """Striped fluid (stripes = labels mod 2): the default method's mesh (top) beside the
    ceiling's (bottom) at each checkpoint, from the same labelled start."""
    import render
    lut = render.stripe_lut()
    rows = []
    for m in (default_method(), fluid.CEILING):
        r = rs.get(m)
        if r is None or not r['snapshots']:
            continue
        entries = [('initial', r['initial'], r['initial_labels'], r['tris'])] + \
            [('%s %.1f s' % (m, t), snap[0], snap[1], snap[2] if len(snap) > 2 else r['tris'])
             for t, snap in sorted(r['snapshots'].items())]
        for title, p, lab, tris in entries:
            poly = render.polydata(p, tris, {'Stripes': (np.asarray(lab) % 2).astype(float)})
            rows.append(dict(poly=poly, title=title, scalars='Stripes', lut=lut))
        cols = len(entries)
    if not rows:
        return None
    c = next(iter(rs.values()))['container']
    cam = render.camera_for([c[0], c[3], c[1], c[4], c[2], c[5]], azimuth=-25, elevation=30,
                            zoom=1.3)
    return render.render_panels(rows, path, panel_size=(300, 230), cols=cols, camera=cam,
                                title_size=12)


def report(args, results):
    by = {}
    for scene, b, m, run in _runs(args):
        by.setdefault((scene, b), {})[m] = runner.get(results, run)
    csv_rows = []
    for (scene, b), rs in by.items():
        for m, r in rs.items():
            for row in r['rows']:
                csv_rows.append([scene, b, m, r['n_vertices']] + [row['t']] +
                                [row[k] for k in fluid.SERIES])
    runner.write_csv(os.path.join(args.out, NAME + '.csv'),
                     ['scene', 'bounds', 'method', 'vertices', 't'] + list(fluid.SERIES), csv_rows)
    folder = os.path.join(args.out, NAME)
    os.makedirs(folder, exist_ok=True)
    for (scene, b), rs in by.items():
        for m, r in rs.items():
            runner.write_csv(os.path.join(folder, '%s_%s_%s_series.csv' % (scene, b, m)),
                             ['t'] + list(fluid.SERIES),
                             np.column_stack([r['times']] + [r['series'][k] for k in
                                                             fluid.SERIES]).tolist())
    files = [plot(by, os.path.join(args.out, NAME + '.png'))]
    if not args.no_render:
        for (scene, b), rs in by.items():
            if b == bounds_modes(args)[0]:
                f = render_scene(rs, scene, os.path.join(args.out, '%s_%s.png' % (NAME, scene)))
                if f:
                    files.append(f)
    md = ['## ' + TITLE, '',
          'Field: vtkMetaballField, radius %g r, spacing %g r, threshold %g; labels in %g m '
          'bands of x at the start, compared with the majority of the particles within %g m; '
          'v_ref Shepard-interpolated from the particles within the kernel radius. Tracker '
          'defaults; default method `%s`; `ceiling` = particle velocity, then projection '
          '(fluid.py). Boxes: %s.' % (
              fluid.KERNEL_RADIUS, fluid.GRID_SPACING, fluid.THRESHOLD, fluid.LABEL_BAND,
              fluid.LABEL_RADIUS, default_method(),
              '; '.join('`%s` = %s' % kv for kv in fluid.BOUNDS.items())), '']
    for (scene, b), rs in by.items():
        first = next(iter(rs.values()))
        md += ['### %s, %s bounds' % (scene, b), '',
               '%d particles, grid %s (h = %.3g m), %d vertices; ms per step: %s.' % (
                   first['n_particles'], 'x'.join(map(str, first['dims'])), first['spacing'],
                   first['n_vertices'],
                   ', '.join('%s %.0f' % (m, r['ms_per_step']) for m, r in rs.items())), '',
               scene_table(rs, MEASURES), '', '<details><summary>surface distance, mesh '
               'quality, largest step</summary>', '', scene_table(rs, QUALITY), '',
               '</details>', '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


def main(argv=None):
    args = build_parser().parse_args(argv)
    if not args.no_render:
        import render
        if render.ensure_display() is False:
            args.no_render = True
    os.makedirs(args.out, exist_ok=True)
    results = runner.execute(runs(args), jobs=args.jobs)
    rep = report(args, results)
    print('\n' + rep['markdown'])
    with open(os.path.join(args.out, NAME + '.md'), 'w') as f:
        f.write(rep['markdown'] + '\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
