"""Probe (not part of run_all): where a fluid scene's tracked mesh loses its labels. Tracks one
cached SPH scene with the defaults (or tracker properties given with --set) and, at each
checkpoint, splits the vertices by where they are and prints for each part its share of the
vertices, the labels carried right (experiment 9's measure), the share off by two bands or more
(a label band is 0.1 m: such a vertex is ten cells or more from its material), and the share
next to a folded triangle (one facing against the field, as experiment 9's `folded`):
  - by the distance to the container's faces: on a face (< 0.5 cell), near one (0.5-3 cells),
    free (3 cells or more); and, within 3 cells, by the nearest face;
  - next to a folded triangle or not.
RESULTS.md section 9's research log, e.g.

    PYTHONPATH=build/lib/python3.11/site-packages:Examples/fluids \\
        /usr/bin/python3 Examples/experiments/probes/fluid_where.py --scene dambreak --until 2.0
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from probe_scene import ProbeScene  # noqa: E402  (it puts experiment 9's modules on the path)
import fluid  # noqa: E402

FACES = ['x low', 'y low', 'z low (floor)', 'x high', 'y high', 'z high']


def line(name, part, valid, right, off, folded):
    m = part & valid
    if m.sum() == 0:
        return
    print('   %-28s %5.1f %% of the vertices, labels right %5.1f %%, off by 2+ bands %5.1f %%, '
          'folded %5.1f %%' % (name, 100.0 * m.sum() / valid.sum(), 100.0 * right[m].mean(),
                              100.0 * np.mean(off[m] >= 2), 100.0 * folded[m].mean()))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('--scene', default='dambreak', help='a cached scene in out/fluids')
    ap.add_argument('--until', type=float, default=2.0, help='last time tracked (s)')
    ap.add_argument('--at', default='0.6,1.0,1.4,2.0', help='checkpoints (s)')
    ap.add_argument('--set', action='append', default=[], metavar='PROPERTY=VALUE',
                    help='a vtkSurfaceTracker property (Python literal)')
    a = ap.parse_args()
    p = ProbeScene(a.scene, a.until, a.set)
    info, tracker, times, h, field = p.info, p.tracker, p.times, p.h, p.field
    checks = [float(c) for c in a.at.split(',')]
    start = tracker.GetOutput()
    sign = fluid.orientation(field.GetOutput(), fluid.numpy_of(
        start.GetPoints().GetData()).astype(np.float64), fluid.triangles(start))
    box = np.array(info['container'], dtype=np.float64).reshape(2, 3)
    for k in range(1, len(times)):
        tracker.UpdateTimeStep(times[k])
        if not any(abs(times[k] - c) < 1e-6 for c in checks):
            continue
        out = tracker.GetOutput()
        pts = fluid.numpy_of(out.GetPoints().GetData()).astype(np.float64)
        carried = fluid.numpy_of(out.GetPointData().GetArray('Label')).astype(np.int64)
        ref, valid = p.particles(k).majority_label(pts)
        right = (carried == ref) & valid
        off = np.abs(carried - ref)
        tris = fluid.triangles(out)
        cos = sign * fluid.facing(field.GetOutput(), pts, tris)
        folded = np.zeros(len(pts), dtype=bool)
        for c in range(3):
            np.logical_or.at(folded, tris[:, c], cos < -0.5)
        faces = np.concatenate([np.abs(pts - box[0]), np.abs(pts - box[1])], axis=1) / h
        nearest, wall = np.argmin(faces, axis=1), faces.min(axis=1)
        print('t = %.2f s: %d vertices, labels right %.1f %% (off by one band %.1f %%, by two or '
              'more %.1f %%), folded %.1f %%' % (
                  times[k], len(pts), 100 * right[valid].mean(), 100 * np.mean(off[valid] == 1),
                  100 * np.mean(off[valid] >= 2), 100 * folded[valid].mean()))
        line('on a face (< 0.5 cell)', wall < 0.5, valid, right, off, folded)
        edges = np.sort(np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]]), axis=1)
        unique, count = np.unique(edges, axis=0, return_counts=True)
        rim = np.zeros(len(pts), dtype=bool)
        rim[unique[count == 1].ravel()] = True
        line('  of them on the mesh rim', (wall < 0.5) & rim, valid, right, off, folded)
        line('  of them inside the mesh', (wall < 0.5) & ~rim, valid, right, off, folded)
        line('near a face (0.5-3 cells)', (wall >= 0.5) & (wall < 3), valid, right, off, folded)
        line('free (3 cells or more)', wall >= 3, valid, right, off, folded)
        for f in range(6):
            line('within 3 cells of %s' % FACES[f], (nearest == f) & (wall < 3), valid, right,
                 off, folded)
        line('next to a folded triangle', folded, valid, right, off, folded)
        line('elsewhere', ~folded, valid, right, off, folded)


if __name__ == '__main__':
    main()
