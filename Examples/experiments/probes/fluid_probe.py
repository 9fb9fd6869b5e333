"""Probe (not part of run_all): one fluid scene tracked with the defaults (or tracker properties
given with --set), every frame's largest step over the fastest particle's, decomposed into the
velocity method's displacement (|Velocity| dt) and fairing's (FairingDisplacement), and the
labels / velocity error of experiment 9 (fluid.py's measures) every 5 frames. Ends with a summary
line: the mean of the labels over those frames (less sensitive to one frame than a checkpoint),
the largest step ratio, and labels / velocity error at 0.2, 0.6, 1.0, 1.4 and 2.0 s.
RESULTS.md section 9's research logs, e.g.

    PYTHONPATH=build/lib/python3.11/site-packages:Examples/fluids \\
        /usr/bin/python3 Examples/experiments/probes/fluid_probe.py --scene dambreak --until 2.0
    ... --scene tiny --set FairingIterations=3 --quiet

Scenes: 'tiny' (Testing/Data/Fluids/tiny) or a cached scene in out/fluids (container bounds).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from probe_scene import ProbeScene  # noqa: E402  (it puts experiment 9's modules on the path)
import fluid  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument('--scene', default='tiny')
    ap.add_argument('--until', type=float, default=None, help='last time tracked (s)')
    ap.add_argument('--set', action='append', default=[], metavar='PROPERTY=VALUE',
                    help='a vtkSurfaceTracker property (Python literal), e.g. FairingIterations=3')
    ap.add_argument('--quiet', action='store_true', help='the summary line only')
    a = ap.parse_args()
    p = ProbeScene(a.scene, a.until, a.set)
    tracker, times, support, particles = p.tracker, p.times, p.support, p.particles
    prev = particles(0)
    pts = fluid.numpy_of(tracker.GetOutput().GetPoints().GetData()).astype(np.float64).copy()
    ratios, measured, summary = [], [], []
    for k in range(1, len(times)):
        dt = times[k] - times[k - 1]
        nxt = particles(k)
        tracker.UpdateTimeStep(times[k])
        out = tracker.GetOutput()
        new = fluid.numpy_of(out.GetPoints().GetData()).astype(np.float64).copy()
        vel = fluid.numpy_of(out.GetPointData().GetArray('Velocity')).astype(np.float64)
        fair = fluid.numpy_of(out.GetPointData().GetArray('FairingDisplacement'))
        fastest = np.linalg.norm(nxt.x - prev.x, axis=1).max()
        moved = np.linalg.norm(new - pts, axis=1)
        i = int(np.argmax(moved))
        ratios.append(moved[i] / fastest)
        lab = err = float('nan')
        if k % 5 == 0:
            carried = fluid.numpy_of(out.GetPointData().GetArray('Label')).astype(np.int64)
            lab = fluid.label_agreement(carried, nxt, new)
            v_ref, valid = nxt.shepard_velocity(new, support)
            err = fluid.velocity_error(vel, v_ref, valid)
            measured.append(lab)
            if any(abs(times[k] - c) < 1e-6 for c in (0.2, 0.6, 1.0, 1.4, 2.0)):
                summary.append('%.1f:%.1f/%.2f' % (times[k], 100 * lab, err))
        if not a.quiet:
            print('%2d t=%.2f step/fastest %.2f  step %.4f (velocity %.4f, fairing %.4f) at %s, '
                  'fastest particle %.4f  labels %.3f velocity error %.2f  steps over 1.5: %d' % (
                      k, times[k], ratios[-1], moved[i], np.linalg.norm(vel[i]) * dt, fair[i],
                      np.round(pts[i], 3), fastest, lab, err, int((moved > 1.5 * fastest).sum())),
                  flush=True)
        pts, prev = new, nxt
    print('SUMMARY mean labels %.1f max ratio %.2f (frame %d) labels/velerr %s' % (
        100 * np.mean(measured), max(ratios), 1 + int(np.argmax(ratios)), ' '.join(summary)))


if __name__ == '__main__':
    main()
