"""Issue 11's targets on the tiny SPH scene, for the tracker's defaults.

These are the numerics' targets (walls, flat regions, a velocity that follows non-rigid flow),
not the harness's: a test not met yet is marked `unittest.expectedFailure` until the numerics
meet it. Since the walls and flat-regions change (25d11d6) no vertex is lost and labels are
carried at least as well as by normal velocity and at 0.6 of the ceiling on this scene.
When a change makes one pass, unittest reports an "unexpected success" and this test FAILS:
remove that test's decorator then (and keep it passing).

Measured at 0.2 / 0.6 / 1.0 s when these were written (tiny scene, container bounds, 0.05 m
label bands, default method rigid completion): stopped 44 / 59 / 59 %; labels right 59 / 31 /
58 % (ceiling 91 / 80 / 73 %, normal velocity 52 / 27 / 45 %); velocity error 0.69 / 0.66 / 0.89
(normal velocity 0.65 / 0.50 / 0.88); largest step 2.3 / 0.6 / 6.0 times the fastest particle's.
With band flow the default (strain-following, bounded fairing): none stopped; labels 75 / 62 /
57 % (normal 50 / 26 / 45 %, ceiling 91 / 80 / 73 %); velocity error 0.18 / 0.28 / 0.36 (normal
0.65 / 0.50 / 0.86: 0.27 / 0.56 / 0.41 of it, so the half is missed at 0.6 s); largest step 2.04
times the fastest particle's (frame 13; the ceiling 1.15).
"""
import unittest

import numpy as np

import fluid  # Examples/experiments (on PYTHONPATH)

_cache = {}


def rows(method):
    """{checkpoint time: measures} of the tiny scene, container bounds."""
    if method not in _cache:
        r = fluid.run_one(fluid.make_run('tiny', fluid.TINY_PVD, method, 'container',
                                         quick=True))
        _cache[method] = ({round(row['t'], 2): row for row in r['rows']}, r)
    return _cache[method]


def default_method():
    from surfacetracking import vtkSurfaceTracker
    return vtkSurfaceTracker.GetVelocityMethodName(vtkSurfaceTracker().GetVelocityMethod())


class Targets(unittest.TestCase):
    def test_no_vertex_lost(self):
        cp, r = rows(default_method())
        self.assertLessEqual(np.nanmax(r['series']['stopped']), 0.01)  # at most 1 %, every frame

    def test_labels_better_than_normal_and_0_6_of_the_ceiling(self):
        d, _ = rows(default_method())
        n, _ = rows('normal')
        c, _ = rows(fluid.CEILING)
        for t in d:
            self.assertGreaterEqual(d[t]['labels'], n[t]['labels'], t)
            self.assertGreaterEqual(d[t]['labels'], 0.6 * c[t]['labels'], t)

    @unittest.expectedFailure  # numerics: item 5's target on the velocity
    def test_velocity_error_half_of_normal(self):
        d, _ = rows(default_method())
        n, _ = rows('normal')
        for t in d:
            self.assertLessEqual(d[t]['velerr'], 0.5 * n[t]['velerr'], t)

    @unittest.expectedFailure  # numerics: no step longer than the field allows (item 4)
    def test_no_step_longer_than_the_particles(self):
        _, r = rows(default_method())
        self.assertLessEqual(np.nanmax(r['series']['step_ratio']), 1.5)


class BandFlow(unittest.TestCase):
    """The band-flow velocity (VelocityMethod BAND_FLOW, the default; by name, so that these hold
    whatever the default): measured on this scene at 0.2 / 0.6 / 1.0 s: labels 75 / 62 / 57 %
    (normal 50 / 26 / 45 %, ceiling 91 / 80 / 73 %), velocity error 0.18 / 0.28 / 0.36 (normal
    0.65 / 0.50 / 0.86), none stopped, largest step 2.04 times the fastest particle's."""

    def test_no_vertex_lost(self):
        _, r = rows('band')
        self.assertLessEqual(np.nanmax(r['series']['stopped']), 0.01)

    def test_labels_better_than_normal_and_0_7_of_the_ceiling(self):
        b, _ = rows('band')
        n, _ = rows('normal')
        c, _ = rows(fluid.CEILING)
        for t in b:
            self.assertGreater(b[t]['labels'], n[t]['labels'] + 0.05, t)
            self.assertGreaterEqual(b[t]['labels'], 0.7 * c[t]['labels'], t)

    def test_velocity_error_0_6_of_normal(self):
        b, _ = rows('band')
        n, _ = rows('normal')
        for t in b:
            self.assertLessEqual(b[t]['velerr'], 0.6 * n[t]['velerr'], t)


if __name__ == '__main__':
    unittest.main(verbosity=2)
