"""The fluid experiment's harness (Examples/experiments/fluid.py) measures what it claims, on
the committed tiny SPH scene and on synthetic data:

- the label measure is 100 % on the labelled start, and the ceiling (particle velocity +
  projection) keeps most labels right later;
- coverage of a mesh against itself is 100 % at distance 0, and falls for a shifted copy;
- Shepard interpolation reproduces a constant velocity exactly and a linear one to first order,
  and the velocity error is 0 for the reference itself and 1 for a mesh at rest;
- the majority label is the most frequent label within the radius;
- the projection puts points onto f = 0 of a metaball field;
- the folded share is 0 on a contour and counts exactly the triangles turned over.
"""
import unittest

import numpy as np

import fluid  # Examples/experiments (on PYTHONPATH)
import particle_series

from surfacetracking import vtkMetaballField

_cache = {}


def tiny(method):
    if method not in _cache:
        _cache[method] = fluid.run_one(fluid.make_run('tiny', fluid.TINY_PVD, method, 'container',
                                                      quick=True))
    return _cache[method]


def lattice(n=9, h=0.02):
    g = np.arange(n) * h
    return np.stack(np.meshgrid(g, g, g, indexing='ij'), -1).reshape(-1, 3)


def particles(x, v, labels=None):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    poly = fluid.point_cloud(x)
    a = numpy_to_vtk(np.ascontiguousarray(v, dtype=np.float32), deep=1)
    a.SetName('velocity')
    poly.GetPointData().AddArray(a)
    labels = np.zeros(len(x), dtype=np.int64) if labels is None else labels
    return fluid.Particles(poly, labels, int(labels.max() - labels.min() + 1))


def one_ball():
    """The field of one metaball of radius 1 at the origin, threshold 0.3, spacing 0.05."""
    field = vtkMetaballField()
    field.SetInputData(fluid.point_cloud(np.array([[0.0, 0.0, 0.0]])))
    field.SetDefaultRadius(1.0)
    field.SetThreshold(0.3)
    field.SetSampleSpacing(0.05)
    field.Update()
    return field.GetOutput()


class Labels(unittest.TestCase):
    def test_start_is_all_right(self):
        for m in (fluid.CEILING, 'normal'):
            self.assertEqual(tiny(m)['series']['labels'][0], 1.0, m)

    def test_ceiling_keeps_labels(self):
        r = tiny(fluid.CEILING)
        rows = {round(row['t'], 2): row for row in r['rows']}
        # measured: 91 / 80 / 73 % at 0.2 / 0.6 / 1.0 s (0.05 m bands); normal velocity 52 / 27 / 45
        self.assertGreater(rows[0.2]['labels'], 0.85)
        self.assertGreater(rows[1.0]['labels'], 0.65)
        self.assertLess(rows[0.2]['velerr'], 0.3)  # its velocity is the particles'
        self.assertGreater(rows[1.0]['coverage'], 0.9)

    def test_majority_label(self):
        x = np.array([[0, 0, 0], [0.01, 0, 0], [0, 0.01, 0], [0.03, 0, 0], [1, 1, 1]], float)
        p = particles(x, np.zeros_like(x), np.array([3, 5, 5, 3, 3]))
        lab, valid = p.majority_label(np.array([[0.0, 0.0, 0.0], [0.5, 0.5, 0.5]]), radius=0.02)
        self.assertEqual(lab[0], 5)  # 5, 5 against one 3 within 0.02 (the 3 at 0.03 is out)
        self.assertEqual(list(valid), [True, False])


class Coverage(unittest.TestCase):
    def setUp(self):
        from vtkmodules.vtkFiltersSources import vtkSphereSource
        s = vtkSphereSource()
        s.SetRadius(0.2)
        s.SetThetaResolution(40)
        s.SetPhiResolution(40)
        s.Update()
        self.mesh = s.GetOutput()

    def test_itself(self):
        cov, dmed, dp95 = fluid.coverage_and_distance(self.mesh, self.mesh, 0.01)
        self.assertEqual(cov, 1.0)
        self.assertEqual(dmed, 0.0)
        self.assertEqual(dp95, 0.0)

    def test_shifted(self):
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        pts = fluid.numpy_of(self.mesh.GetPoints().GetData()).astype(np.float64)
        shifted = fluid.point_cloud(pts + [0.1, 0.0, 0.0])
        shifted.SetPolys(self.mesh.GetPolys())
        cov, dmed, _ = fluid.coverage_and_distance(self.mesh, shifted, 0.01)
        self.assertGreater(cov, 0.05)
        self.assertLess(cov, 0.5)
        self.assertGreater(dmed, 1.5)


class Velocity(unittest.TestCase):
    def test_constant_is_exact(self):
        x = lattice()
        v = np.tile([0.3, -1.2, 0.5], (len(x), 1))
        p = particles(x, v)
        probe = np.random.default_rng(1).uniform(0.02, 0.14, (200, 3))
        vi, valid = p.shepard_velocity(probe, 0.03)
        self.assertTrue(valid.all())
        np.testing.assert_allclose(vi, v[:200], atol=1e-6)  # float32 particle velocities
        self.assertLess(fluid.velocity_error(vi, v[:200], valid), 1e-6)
        self.assertAlmostEqual(fluid.velocity_error(np.zeros_like(vi), vi, valid), 1.0, 6)

    def test_linear_to_first_order(self):
        # v = A x: inside the lattice, Shepard's error is at most |A| times the support radius,
        # and far less where the neighbours are symmetric (lattice points)
        x = lattice()
        A = np.array([[0.5, 1.0, 0.0], [-1.0, 0.2, 0.3], [0.0, 0.4, -0.7]])
        p = particles(x, x @ A.T)
        probe = np.random.default_rng(2).uniform(0.04, 0.12, (300, 3))
        vi, valid = p.shepard_velocity(probe, 0.03)
        err = np.linalg.norm(vi - probe @ A.T, axis=1)
        self.assertTrue(valid.all())
        self.assertLess(err.max(), np.linalg.norm(A, 2) * 0.03)
        inner = x[(x > 0.05).all(1) & (x < 0.11).all(1)]
        vl, _ = p.shepard_velocity(inner, 0.03)
        np.testing.assert_allclose(vl, inner @ A.T, atol=1e-5)

    def test_no_particle_in_reach_is_invalid(self):
        p = particles(lattice(3), np.ones((27, 3)))
        _, valid = p.shepard_velocity(np.array([[1.0, 1.0, 1.0]]), 0.03)
        self.assertFalse(valid[0])


class Projection(unittest.TestCase):
    def test_onto_the_surface(self):
        proj = fluid.Projector(one_ball())
        rng = np.random.default_rng(3)
        d = rng.normal(size=(100, 3))
        d /= np.linalg.norm(d, axis=1)[:, None]
        start = d * rng.uniform(0.5, 0.85, (100, 1))
        x, ok = proj.project(start)
        radius = np.sqrt(1.0 - 0.3 ** (1.0 / 3.0))  # (1 - r^2)^3 = T
        self.assertTrue(ok.all())
        np.testing.assert_allclose(np.linalg.norm(x, axis=1), radius, atol=2e-3)
        flat = np.array([[0.0, 0.0, 1.1]])  # beyond the support: f = -T, no gradient
        y, ok = proj.project(flat)
        self.assertFalse(ok[0])
        np.testing.assert_array_equal(y, flat)


if __name__ == '__main__':
    unittest.main(verbosity=2)


class Folded(unittest.TestCase):
    def test_turned_over_triangles(self):
        image = one_ball()
        mesh = fluid.contour(image)
        pts = fluid.numpy_of(mesh.GetPoints().GetData()).astype(np.float64)
        tris = fluid.triangles(mesh)
        sign = fluid.orientation(image, pts, tris)
        self.assertEqual(fluid.folded_share(image, pts, tris, sign), 0.0)
        # the start's orientation, whichever it is: reversed triangles all face against it
        self.assertEqual(fluid.folded_share(image, pts, tris[:, ::-1], sign), 1.0)
        self.assertEqual(fluid.orientation(image, pts, tris[:, ::-1]), -sign)
        # a cap turned over (the triangles with centroid z > 0.3): that share, exactly
        cap = pts[tris].mean(axis=1)[:, 2] > 0.3
        turned = tris.copy()
        turned[cap] = turned[cap][:, ::-1]
        self.assertGreater(cap.mean(), 0.05)
        self.assertAlmostEqual(fluid.folded_share(image, pts, turned, sign), cap.mean(), 12)
