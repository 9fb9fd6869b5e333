"""Numeric checks of the experiments at reduced size (the claims RESULTS.md rests on):

- rotation (experiment 2): rigid completion and curvature invariance beat total velocity;
- translation (experiment 1): curvature invariance equals total velocity (both near exact) and
  normal velocity is far off;
- orbit (experiment 4, half a revolution, no fairing): total velocity, curvature invariance and rigid
  completion keep the ball, normal velocity loses it;
- non-rigid scene (experiment 2's `nonrigid`: the three balls under a time-varying affine map,
  half a period): rigid completion no worse than curvature invariance;
- band flow (not the default): on the rotation at least as good as rigid completion, exact on
  the translation as total velocity, and on the non-rigid scene without fairing (an affine
  motion, which its neighbourhood fits represent) under 1 % sigma;
- convergence (experiment 7): halving the grid spacing and the frame step together cuts the
  error of rigid completion by more than 2x (order > 1).
"""
import unittest

import runner  # Examples/experiments (on PYTHONPATH)
import scenes

_cache = {}


def error(scene, method, **kw):
    """(mean over frames, at the end) of the mean vertex error, % sigma."""
    run = runner.make_run(scene, method, **kw)
    k = runner.key(run)
    if k not in _cache:
        r = runner.run_one(run)
        s = runner.summary(r)
        _cache[k] = (s['mean'], s['mean_rev'])
        print('%-70s mean %.4f %%, end %.4f %%' % (r['label'], s['mean'], s['mean_rev']))
    return _cache[k]


class Rotation(unittest.TestCase):
    SIZE = dict(grid=32, frames=48, revolutions=1.0 / 3.0)

    def test_rigid_and_curvature_beat_total(self):
        e = {m: error('rotation', m, **self.SIZE)[0] for m in scenes.METHOD_NAMES}
        self.assertLess(e['rigid'], 0.25 * e['total'])
        self.assertLess(e['rigid'], 3.0)
        self.assertLess(e['curvature'], 0.75 * e['total'])
        self.assertLess(e['total'], e['normal'])


class Translation(unittest.TestCase):
    SIZE = dict(grid=32, frames=48, revolutions=0.5)

    def test_curvature_equals_total(self):
        e = {m: error('translation', m, **self.SIZE)[0] for m in scenes.METHOD_NAMES}
        # measured: total 0.0341, curvature 0.0340, rigid 0.0339 % sigma
        self.assertLess(e['total'], 0.1)
        self.assertLess(abs(e['curvature'] - e['total']), 0.1 * e['total'] + 0.002)
        self.assertLess(abs(e['rigid'] - e['total']), 0.1 * e['total'] + 0.002)
        self.assertGreater(e['normal'], 100.0 * e['total'])


class Orbit(unittest.TestCase):
    SIZE = dict(grid=32, frames=120, revolutions=0.5, params=dict(FairingIterations=0))

    def test_ball_kept(self):
        e = {m: error('orbit', m, **self.SIZE)[0] for m in scenes.METHOD_NAMES}
        for m in ('total', 'curvature', 'rigid'):
            self.assertLess(e[m], 1.5, m)
        self.assertGreater(e['normal'], 20.0)


class NonRigid(unittest.TestCase):
    SIZE = dict(grid=32, frames=48, revolutions=0.5)

    def test_rigid_no_worse_than_curvature(self):
        e = {m: error('nonrigid', m, **self.SIZE) for m in ('curvature', 'rigid')}
        # measured: curvature 9.70 / 13.98, rigid 5.86 / 7.91 % sigma (mean / end)
        self.assertLessEqual(e['rigid'][0], e['curvature'][0])
        self.assertLessEqual(e['rigid'][1], e['curvature'][1])
        self.assertLess(e['rigid'][0], 7.0)  # a regression of ~20 % fails


class Convergence(unittest.TestCase):
    def test_rigid_order(self):
        # experiment 7's first joint step (grid 25 -> 49, 40 -> 80 frames/rev), an eighth of a
        # revolution: measured 1.255 -> 0.392 % sigma, ratio 3.2 (order 1.7)
        coarse = error('rotation', 'rigid', grid=25, frames=40, revolutions=0.125)[0]
        fine = error('rotation', 'rigid', grid=49, frames=80, revolutions=0.125)[0]
        self.assertGreater(coarse / fine, 2.0)


class BandFlow(unittest.TestCase):
    def test_rigid_scenes(self):
        # measured: rotation rigid 1.57, band 0.056; translation total 0.0341, band 0.0336 % sigma
        rot = {m: error('rotation', m, **Rotation.SIZE)[0] for m in ('rigid', 'band')}
        tra = {m: error('translation', m, **Translation.SIZE)[0] for m in ('total', 'band')}
        self.assertLessEqual(rot['band'], rot['rigid'])
        self.assertLess(rot['band'], 1.0)
        self.assertLess(abs(tra['band'] - tra['total']), 0.1 * tra['total'] + 0.002)

    def test_nonrigid_affine_without_fairing(self):
        # measured: rigid 10.4 / 10.9, band 0.036 / 0.027 % sigma (mean / end)
        size = dict(NonRigid.SIZE, params=dict(FairingIterations=0))
        e = {m: error('nonrigid', m, **size) for m in ('rigid', 'band')}
        self.assertLess(e['band'][0], 1.0)
        self.assertLess(e['band'][1], 1.0)
        self.assertLess(e['band'][0], 0.2 * e['rigid'][0])

    def test_nonrigid_affine_with_fairing(self):
        # The springs' rest lengths follow the fitted strain (BandFlowOptions::strainRestLengths):
        # measured band 0.188 / 0.220 % sigma (mean / end) with the default fairing, against
        # 3.91 / 3.21 with the initial rest lengths, which resist the strain; rigid 5.86 / 7.91.
        e = {m: error('nonrigid', m, **NonRigid.SIZE) for m in ('rigid', 'band')}
        self.assertLess(e['band'][0], 1.0)
        self.assertLess(e['band'][1], 1.0)
        self.assertLess(e['band'][0], 0.1 * e['rigid'][0])


if __name__ == '__main__':
    unittest.main(verbosity=2)
