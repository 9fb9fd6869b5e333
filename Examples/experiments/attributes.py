"""Attribute advection: paint the initial mesh, track it, look at the paint.

The Flying Edges contour of frame 0 is painted with point scalars 'Stripes' (0/1 stripes, 0.25
sigma wide, across the blobs) and texture coordinates 'TCoords' (a planar projection along z,
shown with a generated checker texture), and given to vtkSurfaceTracker as its Surface input:
every point array passes through, so the paint rides with the vertices. After the three-ball
rotation each method's mesh is rendered with its carried paint. With rigid completion (and, where
its rows see the motion, curvature invariance) the pattern turns with the blobs and comes back
where it started; with normal velocity the vertices do not turn and the paint smears.

'Stripe mismatch' is the share of vertices whose carried stripe differs from the stripe of the
material point now under them (the exact motion pulled back).

    python3 attributes.py [--revolutions 3] [--grid 48] [--frames 120] [--out out/experiments]
"""
import os
import sys

import numpy as np

import runner
import scenes

NAME = 'attributes'
TITLE = 'Attribute advection: painted mesh after the three-ball rotation'


def build_parser():
    p = runner.parser(__doc__, 'out/experiments')
    p.add_argument('--scene', default='rotation', help='default %(default)s')
    return p


def scene_configs(args):
    return scenes.configs(args, [args.scene])


def _runs(args):
    cfg = scene_configs(args)[0]
    return [(m, runner.make_run(cfg['name'], m, cfg=cfg, paint=True,
                                pvd=os.path.join(args.out, NAME, m), pvd_every=10))
            for m in runner.methods(args)]


def runs(args):
    return [r for _, r in _runs(args)]


def stripe_mismatch(r):
    """Share of vertices whose carried stripe is not the stripe of the material now under it."""
    src = scenes.make_source(r['sim']['scene'], r['sim']['frames'], r['sim']['revolutions'])
    rot, c = [0.0] * 9, [0.0] * 3
    src.GetRigidMotion(r['times'][-1], rot, c)
    R = np.array(rot).reshape(3, 3)
    pulled = (r['final'] - np.array(c)) @ R  # R^T (x - c), row vectors
    return float(np.mean(runner.stripes(pulled) != r['arrays']['Stripes'].astype(np.int64)))


def panels(results_by_method, initial=None):
    """Two rows (stripes as point scalars; checker texture on the carried TCoords): the initial
    mesh, then each method's tracked mesh."""
    import render
    from vtkmodules.util.numpy_support import numpy_to_vtk
    ms = list(results_by_method)
    any_r = results_by_method[ms[0]]
    lut = render.stripe_lut()
    tex = render.checker_texture(runner.CHECKER_CELLS)
    # the initial panel: the painted arrays at the initial positions (each result's own mesh:
    # remeshing changes the triangles)
    entries = [('initial', any_r['initial'], any_r['initial_arrays'], any_r['initial_tris'])] \
        if initial is None else [initial]
    entries += [(scenes.METHOD_LABEL[m], results_by_method[m]['final'],
                 results_by_method[m]['arrays'], results_by_method[m]['tris']) for m in ms]
    row1, row2 = [], []
    for title, pts, arrays, tris in entries:
        poly = render.polydata(pts, tris, {'Stripes': arrays['Stripes']})
        row1.append(dict(poly=poly, title=title, scalars='Stripes', lut=lut))
        poly2 = render.polydata(pts, tris)
        tc = numpy_to_vtk(np.ascontiguousarray(arrays['TCoords']), deep=1)
        tc.SetName('TCoords')
        poly2.GetPointData().SetTCoords(tc)
        row2.append(dict(poly=poly2, title='', texture=tex, color=(1.0, 1.0, 1.0)))
    return row1 + row2, len(entries)


def camera(r):
    import render
    return render.camera_for(r['bounds'], azimuth=-10, elevation=62, zoom=2.1)


def check_passed_through(r):
    for name in ('Stripes', 'TCoords'):
        if name not in r['arrays']:
            raise RuntimeError('point array %s did not pass through the tracker' % name)


def report(args, results):
    rs = {}
    for m, run in _runs(args):
        r = runner.get(results, run)
        check_passed_through(r)
        rs[m] = r
    first = next(iter(rs.values()))
    rows, table = [], []
    for m, r in rs.items():
        s = runner.summary(r)
        mis = stripe_mismatch(r)
        rows.append([m, r['n_vertices'], s['mean'], s['mean_rev'], 100.0 * mis])
        table.append([scenes.METHOD_LABEL[m], runner.fmt_err(s['mean']),
                      runner.fmt_err(s['mean_rev']), '%.1f %%' % (100.0 * mis)])
    runner.write_csv(os.path.join(args.out, NAME + '.csv'),
                     ['method', 'vertices', 'mean_err', 'end_mean_err', 'stripe_mismatch_pct'],
                     rows)
    files = []
    if not args.no_render:
        import render
        ps, cols = panels(rs)
        files.append(render.render_panels(ps, os.path.join(args.out, NAME + '.png'),
                                          panel_size=(250, 220), cols=cols, camera=camera(first),
                                          title_size=13))
    cfg = scene_configs(args)[0]
    md = ['## ' + TITLE, '',
          'Scene `%s`, %g revolutions x %d frames/rev, grid %d (%d vertices), default tracker '
          'settings; the painted contour is the tracker\'s Surface input. Vertex error in %% '
          'sigma (mean over frames, end) and the share of vertices carrying the wrong stripe at '
          'the end.' % (cfg['name'], cfg['revolutions'], cfg['frames'], cfg['grid'],
                        first['n_vertices']), '',
          runner.markdown_table(['method', 'mean', 'end', 'stripe mismatch'], table), '']
    return dict(title=TITLE, markdown='\n'.join(md), files=files)


if __name__ == '__main__':
    runner.standalone(sys.modules[__name__])
