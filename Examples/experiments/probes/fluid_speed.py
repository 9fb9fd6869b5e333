"""Probe (not part of run_all): how fast the tracked fluid surface moves along itself, against the
particles. Tracks one cached SPH scene with the defaults (or tracker properties given with --set)
and, every 5 frames, splits the vertices into those within 3 cells of a container face (the sheets
along the walls) and the others (the free surface), and prints for each part the median tangential
speed of the tracker's `Velocity` over the median tangential speed of the particles (Shepard-
interpolated as experiment 9's velocity error, both in the plane of the mesh's vertex normal), the
median cosine between the two tangential velocities, the median `Determinacy`, and experiment 9's
velocity error (median |v - v_ref| / rms |v_ref|) of the part. RESULTS.md section 9's research
log, e.g.

    PYTHONPATH=build/lib/python3.11/site-packages:Examples/fluids \\
        /usr/bin/python3 Examples/experiments/probes/fluid_speed.py --scene dambreak --until 2.0
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from probe_scene import ProbeScene  # noqa: E402  (it puts experiment 9's modules on the path)
import fluid  # noqa: E402


def vertex_normals(pts, tris):
    n = np.zeros_like(pts)
    face = np.cross(pts[tris[:, 1]] - pts[tris[:, 0]], pts[tris[:, 2]] - pts[tris[:, 0]])
    for c in range(3):
        np.add.at(n, tris[:, c], face)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('--scene', default='dambreak', help='a cached scene in out/fluids')
    ap.add_argument('--until', type=float, default=2.0, help='last time tracked (s)')
    ap.add_argument('--set', action='append', default=[], metavar='PROPERTY=VALUE',
                    help='a vtkSurfaceTracker property (Python literal)')
    a = ap.parse_args()
    p = ProbeScene(a.scene, a.until, a.set)
    tracker, times, h = p.tracker, p.times, p.h
    box = np.array(p.info['container'], dtype=np.float64).reshape(2, 3)
    print('t (s)  part         vertices  |V_t| / |v_t|  cos(V_t, v_t)  Determinacy  velocity error'
          '  |v_t| (m/s)')
    for k in range(1, len(times)):
        tracker.UpdateTimeStep(times[k])
        if k % 5:
            continue
        out = tracker.GetOutput()
        pts = fluid.numpy_of(out.GetPoints().GetData()).astype(np.float64)
        V = fluid.numpy_of(out.GetPointData().GetArray('Velocity')).astype(np.float64)
        det = fluid.numpy_of(out.GetPointData().GetArray('Determinacy')).astype(np.float64)
        v_ref, valid = p.particles(k).shepard_velocity(pts, p.support)
        n = vertex_normals(pts, fluid.triangles(out))
        Vt = V - np.sum(V * n, axis=1, keepdims=True) * n
        vt = v_ref - np.sum(v_ref * n, axis=1, keepdims=True) * n
        wall = np.concatenate([np.abs(pts - box[0]), np.abs(pts - box[1])], axis=1).min(axis=1) / h
        for name, m in [('wall sheets', (wall < 3) & valid), ('free surface', (wall >= 3) & valid)]:
            if m.sum() < 5:
                continue
            sv, sr = np.linalg.norm(Vt[m], axis=1), np.linalg.norm(vt[m], axis=1)
            cos = np.sum(Vt[m] * vt[m], axis=1) / np.maximum(sv * sr, 1e-300)
            err = fluid.velocity_error(V[m], v_ref[m], np.ones(m.sum(), dtype=bool))
            print('%5.2f  %-12s %8d  %13.2f  %13.2f  %11.3f  %14.2f  %11.3f' % (
                times[k], name, m.sum(), np.median(sv) / max(np.median(sr), 1e-300),
                np.median(cos), np.median(det[m]), err, np.median(sr)), flush=True)


if __name__ == '__main__':
    main()
