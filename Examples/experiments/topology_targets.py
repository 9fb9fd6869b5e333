"""Issue 12's targets on the topology scenes (topology_scenes.py): two balls fusing and parting
('merge') and a dumbbell pinching in two ('pinch'), tracked with Remeshing and TopologyChange
on (--no-remeshing: TopologyChange alone, the defaults); every frame measured against a fresh
Flying Edges contour of the field:

- coverage: the share of the contour's points within one cell of the mesh's triangles;
- off: the share of the mesh's vertices farther than one cell from the contour;
- components (mesh / field) and self-intersections (pairs of triangles sharing no vertex);
- min-angle 1st percentile (degrees) and edge length p99 / p1;
- labels: the share of vertices whose 'ball' label (the side of x = 0 at the start, an int
  array carried by the tracker) is the side they are on now;
- cost: the filter's time per step with the options on against the same run with both off
  (wall clock, one thread: the load of the machine is printed with it).

Renderings (--render PNG): the striped surface (an int array 'stripe', bands across x at the
start) fusing and parting, with the mesh's edges, at a few frames of 'merge'.

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 \\
        Examples/experiments/topology_targets.py --grid 40 --render out/topology/merge.png
"""
import argparse
import os
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import topology_scenes  # noqa: E402
from topology_scenes import contour, field_source  # noqa: E402

STRIPE_WIDTH = 0.25


def labelled(surface):
    x = vtk_to_numpy(surface.GetPoints().GetData())
    for name, values in (('ball', x[:, 0] > 0), ('stripe', np.floor(x[:, 0] / STRIPE_WIDTH) % 2)):
        a = vtkIntArray()
        a.SetName(name)
        for v in values.astype(int):
            a.InsertNextValue(int(v))
        surface.GetPointData().AddArray(a)
    return surface


def track(name, grid, on, frames, measure=True, keep=(), remeshing=True):
    """Per-frame rows (dicts) and the meshes at the frame indices in `keep`."""
    from surfacetracking import vtkSurfaceMeshMeasures, vtkSurfaceTracker
    scene = topology_scenes.make_scene(name, frames=frames)
    src, h = field_source(scene, grid)
    src.UpdateTimeStep(scene.t0)
    surface = labelled(contour(src.GetOutputDataObject(0)))
    tr = vtkSurfaceTracker()
    tr.SetInputConnection(src.GetOutputPort())
    tr.SetSurfaceData(surface)
    tr.SetStartTime(scene.t0)
    tr.SetRemeshing(on and remeshing)
    tr.SetTopologyChange(on)
    rows, kept, seconds = [], {}, []
    for k, t in enumerate(scene.times()):
        src.UpdateTimeStep(t)  # the field first, so that the tracker's time is the filter's own
        start = time.perf_counter()
        tr.UpdateTimeStep(t)
        if k:
            seconds.append(time.perf_counter() - start)
        out = tr.GetOutput()
        if k in keep:
            copy = out.NewInstance()
            copy.DeepCopy(out)
            kept[k] = (t, copy)
        if not measure:
            continue
        fresh = contour(src.GetOutputDataObject(0))
        q = [0.0] * 5
        vtkSurfaceMeshMeasures.MeasureQuality(out, q)
        d = vtkDoubleArray()
        vtkSurfaceMeshMeasures.Distances(fresh, out, d)
        coverage = float(np.mean(vtk_to_numpy(d) <= h))
        vtkSurfaceMeshMeasures.Distances(out, fresh, d)
        off = float(np.mean(vtk_to_numpy(d) > h))
        x = vtk_to_numpy(out.GetPoints().GetData())
        ball = vtk_to_numpy(out.GetPointData().GetArray('ball'))
        rows.append(dict(
            t=float(t), vertices=out.GetNumberOfPoints(), coverage=coverage, off=off,
            components=vtkSurfaceMeshMeasures.CountComponents(out),
            field_components=vtkSurfaceMeshMeasures.CountComponents(fresh),
            self_intersections=int(vtkSurfaceMeshMeasures.CountSelfIntersections(out, 2.0 * h)),
            angle_p1=q[1], edge_ratio=q[4] / q[2] if q[2] > 0 else np.inf,
            labels=float(np.mean(ball == (x[:, 0] > 0)))))
    fd = tr.GetOutput().GetFieldData()
    counts = {n: int(vtk_to_numpy(fd.GetArray(n)).sum()) for n in
              ('RemeshSplits', 'RemeshCollapses', 'RemeshFlips', 'TopologyEvents',
               'TopologyFallbacks') if fd.GetArray(n) is not None}
    return rows, kept, float(np.mean(seconds)), counts


def summary(name, rows, cost, counts):
    r = {k: np.array([row[k] for row in rows]) for k in rows[0]}
    wrong = int(np.sum(r['components'] != r['field_components']))
    print(f"\n{name}: {len(rows)} frames, {int(r['vertices'].min())}-{int(r['vertices'].max())} "
          f"vertices; counts {counts}")
    print('| target | worst frame | met |')
    print('|---|---|---|')
    lines = [
        ('coverage >= 99.5 %', '%.2f %%' % (100 * r['coverage'].min()), r['coverage'].min() >= 0.995),
        ('vertices > 1 cell <= 0.5 %', '%.2f %%' % (100 * r['off'].max()), r['off'].max() <= 0.005),
        ("components = the field's", '%d frames differ' % wrong, wrong == 0),
        ('no self-intersections', '%d pairs' % r['self_intersections'].max(),
         r['self_intersections'].max() == 0),
        ('min-angle p1 >= 20 deg', '%.1f' % r['angle_p1'].min(), r['angle_p1'].min() >= 20.0),
        ('edge p99/p1 <= 4', '%.2f' % r['edge_ratio'].max(), r['edge_ratio'].max() <= 4.0),
        ('labels on their ball >= 95 % (last frame)', '%.1f %%' % (100 * r['labels'][-1]),
         r['labels'][-1] >= 0.95),
        ('cost <= 30 % of a step', '%+.0f %% (%.1f ms / step on, %.1f off)' % (
            100 * (cost[0] - cost[1]) / cost[1], 1e3 * cost[0], 1e3 * cost[1]),
         cost[0] - cost[1] <= 0.3 * cost[1]),
    ]
    for target, value, met in lines:
        print(f"| {target} | {value} | {'yes' if met else 'no'} |")
    bad = (r['components'] != r['field_components']) | (r['self_intersections'] > 0) | \
        (r['coverage'] < 0.995) | (r['off'] > 0.005)
    for k in np.flatnonzero(bad):
        print('  t = %.3f: components %d (field %d), %d self-intersecting pairs, coverage %.2f %%, '
              'off %.2f %%' % (r['t'][k], r['components'][k], r['field_components'][k],
                               r['self_intersections'][k], 100 * r['coverage'][k],
                               100 * r['off'][k]))


def render_frames(kept, path):
    import render as rnd
    panels, points = [], []
    for k in sorted(kept):
        t, mesh = kept[k]
        points.append(vtk_to_numpy(mesh.GetPoints().GetData()))
        mesh.GetPointData().SetActiveScalars('stripe')
        panels.append(dict(poly=mesh, title='t = %.2f, %d vertices' % (t, mesh.GetNumberOfPoints()),
                           scalars='stripe', lut=rnd.stripe_lut(), edges=True))
    camera = rnd.camera_for(rnd.bounds_of(*points), azimuth=-20.0, elevation=30.0, zoom=1.1)
    rnd.render_panels(panels, path, panel_size=(360, 260), cols=len(panels), camera=camera)
    print('wrote', path)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument('--grid', type=int, default=40)
    p.add_argument('--frames', type=int, default=120, help='frames per unit time')
    p.add_argument('--scenes', default='merge,pinch')
    p.add_argument('--render', help='PNG of the striped surface fusing and parting (merge)')
    p.add_argument('--no-remeshing', action='store_true',
                   help='TopologyChange alone (the defaults), Remeshing off')
    a = p.parse_args()
    if a.render:
        import render
        render.ensure_display()  # re-executes under xvfb-run when there is no display
    print('load average: %.2f %.2f %.2f' % os.getloadavg())
    for name in a.scenes.split(','):
        n = topology_scenes.make_scene(name, frames=a.frames).GetNumberOfTimeSteps()
        keep = set(np.linspace(0, n - 1, 6).round().astype(int)) if a.render and name == 'merge' \
            else set()
        rows, kept, on, counts = track(name, a.grid, True, a.frames, keep=keep,
                                       remeshing=not a.no_remeshing)
        _, _, off, _ = track(name, a.grid, False, a.frames, measure=False)
        summary(name, rows, (on, off), counts)
        if kept:
            render_frames(kept, a.render)
    print('load average: %.2f %.2f %.2f' % os.getloadavg())
    return 0


if __name__ == '__main__':
    sys.exit(main())
