"""Tests of vtkMetaballField: the sampled field is f = sum_i w_i (1 - r_i^2)^3 - T (paper Eq. 13).

Run: PYTHONPATH=<build>/lib/python3.11/site-packages /usr/bin/python3 TestMetaballField.py
"""
import math
import unittest

import numpy as np
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_DOUBLE, VTK_STRING
from vtkmodules.vtkCommonCore import (
    vtkDoubleArray,
    vtkFloatArray,
    vtkIntArray,
    vtkPoints,
    vtkSMPTools,
)
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

from surfacetracking import vtkMetaballField, vtkPaperSceneSource

TOL = 1e-12


def make_particles(centres, radii=None, weights=None, radius_type=vtkDoubleArray,
                   weight_type=vtkDoubleArray):
    """A vtkPolyData of points (no cells needed) with optional Radius / Weight arrays."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for c in centres:
        points.InsertNextPoint(c)
    poly = vtkPolyData()
    poly.SetPoints(points)
    for name, values, array_type in (("Radius", radii, radius_type),
                                     ("Weight", weights, weight_type)):
        if values is not None:
            array = array_type()
            array.SetName(name)
            for v in values:
                array.InsertNextValue(v)
            poly.GetPointData().AddArray(array)
    return poly


def grid_points(image):
    """#points by 3 coordinates origin + ijk * spacing, x fastest (from the image geometry)."""
    e = image.GetExtent()
    o = np.array(image.GetOrigin())
    s = np.array(image.GetSpacing())
    k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1),
                          np.arange(e[0], e[1] + 1), indexing="ij")
    ijk = np.stack([i.ravel(), j.ravel(), k.ravel()], axis=1)
    return o + ijk * s


def metaball(x, centres, radii, weights, threshold):
    """Eq. 13 at the #points by 3 positions x, terms summed in particle order."""
    f = np.zeros(len(x))
    for c, sigma, w in zip(centres, radii, weights):
        r2 = np.sum((x - np.asarray(c)) ** 2, axis=1) / sigma ** 2
        f += np.where(r2 < 1.0, w * (1.0 - np.minimum(r2, 1.0)) ** 3, 0.0)
    return f - threshold


def metaball_at(x, centres, radii, weights, threshold):
    """Eq. 13 at one point, written out term by term."""
    total = 0.0
    for c, sigma, w in zip(centres, radii, weights):
        r = math.dist(x, c) / sigma
        if r < 1.0:
            total += w * (1.0 - r * r) ** 3
    return total - threshold


def rotation_field():
    """The paper's rotation scene (12 frames, one revolution) through a 30x31x20 field."""
    source = vtkPaperSceneSource()
    source.SetSceneToRotation()
    source.SetFramesPerRevolution(12)
    source.SetRevolutions(1.0)
    bounds = [0.0] * 6
    source.GetSuggestedBounds(bounds)
    field = vtkMetaballField()
    field.SetInputConnection(source.GetOutputPort())
    field.SetModelBounds(bounds)
    field.SetSampleDimensions(30, 31, 20)
    field.SetThreshold(source.GetSuggestedThreshold())
    return source, field


def values(image):
    return vtk_to_numpy(image.GetPointData().GetArray("Metaball")).copy()


class MessageLog:
    """Collects the warning / error texts an object emits (and keeps them off the console)."""

    def __init__(self, obj):
        self.warnings = []
        self.errors = []

        @calldata_type(VTK_STRING)
        def on_warning(caller, event, text):
            self.warnings.append(text)

        @calldata_type(VTK_STRING)
        def on_error(caller, event, text):
            self.errors.append(text)

        self._callbacks = (on_warning, on_error)
        obj.AddObserver("WarningEvent", on_warning)
        obj.AddObserver("ErrorEvent", on_error)


class TestMetaballField(unittest.TestCase):
    def setUp(self):
        self.bounds = (-1.0, 1.2, -1.1, 1.0, -0.9, 1.0)
        self.dims = (23, 22, 21)

    def sample(self, poly, threshold=0.3, radius=1.0, weight=1.0):
        field = vtkMetaballField()
        field.SetInputData(poly)
        field.SetModelBounds(self.bounds)
        field.SetSampleDimensions(self.dims)
        field.SetThreshold(threshold)
        field.SetDefaultRadius(radius)
        field.SetDefaultWeight(weight)
        self.log = MessageLog(field)
        field.Update()
        self.field = field  # keep the pipeline alive with its output
        return field.GetOutput()

    def test_defaults(self):
        field = vtkMetaballField()
        self.assertEqual(field.GetModelBounds(), (0.0,) * 6)  # automatic
        self.assertEqual(field.GetBoundsMargin(), 4.0)
        self.assertEqual(field.GetSampleSpacing(), 0.0)
        self.assertEqual(field.GetSampleDimensions(), (64, 64, 64))
        self.assertEqual(field.GetThreshold(), 0.3)
        self.assertEqual(field.GetDefaultRadius(), 1.0)
        self.assertEqual(field.GetDefaultWeight(), 1.0)

    def test_single_particle_matches_formula(self):
        c = (0.13, -0.27, 0.05)
        image = self.sample(make_particles([c]), threshold=0.3, radius=0.8, weight=1.5)
        f = values(image)
        x = grid_points(image)
        np.testing.assert_allclose(f, metaball(x, [c], [0.8], [1.5], 0.3), rtol=0, atol=TOL)
        # Several grid points inside the support, checked one by one through VTK's geometry.
        inside = np.flatnonzero(np.linalg.norm(x - c, axis=1) < 0.8)
        self.assertGreater(len(inside), 500)
        for pid in inside[:: len(inside) // 7]:
            expected = metaball_at(image.GetPoint(pid), [c], [0.8], [1.5], 0.3)
            self.assertGreater(expected, -0.3)
            self.assertAlmostEqual(f[pid], expected, delta=TOL)
        self.assertEqual(self.log.warnings, [])

    def test_outside_support_is_minus_threshold(self):
        c = (0.13, -0.27, 0.05)
        image = self.sample(make_particles([c]), threshold=0.45, radius=0.6)
        r = np.linalg.norm(grid_points(image) - c, axis=1) / 0.6
        f = values(image)
        outside = r > 1.0 + 1e-9
        self.assertTrue(outside.any() and (~outside).any())
        self.assertTrue(np.all(f[outside] == -0.45))
        self.assertTrue(np.all(f[r < 1.0 - 1e-9] > -0.45))

    def test_radius_and_weight_arrays_override_defaults(self):
        centres = [(0.1, 0.2, -0.1), (-0.4, -0.3, 0.2)]
        # Any numeric type: float radii, integer weights.
        poly = make_particles(centres, radii=[0.75, 0.5], weights=[2, 3],
                              radius_type=vtkFloatArray, weight_type=vtkIntArray)
        image = self.sample(poly, threshold=0.2, radius=5.0, weight=-1.0)
        expected = metaball(grid_points(image), centres, [0.75, 0.5], [2.0, 3.0], 0.2)
        np.testing.assert_allclose(values(image), expected, rtol=0, atol=TOL)

        # Only a Radius array: the weight is the default.
        image = self.sample(make_particles(centres, radii=[0.75, 0.5]), threshold=0.2,
                            radius=5.0, weight=0.7)
        expected = metaball(grid_points(image), centres, [0.75, 0.5], [0.7, 0.7], 0.2)
        np.testing.assert_allclose(values(image), expected, rtol=0, atol=TOL)

        # Only a Weight array: the radius is the default.
        image = self.sample(make_particles(centres, weights=[2, 3]), threshold=0.2, radius=0.9)
        expected = metaball(grid_points(image), centres, [0.9, 0.9], [2.0, 3.0], 0.2)
        np.testing.assert_allclose(values(image), expected, rtol=0, atol=TOL)

    def test_multi_component_radius_array_is_ignored(self):
        poly = make_particles([(0.0, 0.0, 0.0)])
        radius = vtkDoubleArray()
        radius.SetName("Radius")
        radius.SetNumberOfComponents(2)
        radius.InsertNextTuple2(0.3, 0.3)
        poly.GetPointData().AddArray(radius)
        image = self.sample(poly, radius=0.7)
        expected = metaball(grid_points(image), [(0.0, 0.0, 0.0)], [0.7], [1.0], 0.3)
        np.testing.assert_allclose(values(image), expected, rtol=0, atol=TOL)
        self.assertEqual(len(self.log.warnings), 1)

    def test_two_particles_sum(self):
        a, b = (0.2, 0.1, 0.0), (-0.3, 0.0, 0.15)
        fa = values(self.sample(make_particles([a]), threshold=0.3, radius=0.7))
        fb = values(self.sample(make_particles([b]), threshold=0.3, radius=0.7))
        image = self.sample(make_particles([a, b]), threshold=0.3, radius=0.7)
        fab = values(image)
        np.testing.assert_allclose(fab + 0.3, (fa + 0.3) + (fb + 0.3), rtol=0, atol=TOL)
        overlap = (fa > -0.3) & (fb > -0.3)
        self.assertGreater(np.count_nonzero(overlap), 100)
        np.testing.assert_allclose(
            fab, metaball(grid_points(image), [a, b], [0.7, 0.7], [1, 1], 0.3), rtol=0, atol=TOL)

    def test_grid_geometry(self):
        image = self.sample(make_particles([(0.0, 0.0, 0.0)]))
        self.assertEqual(image.GetExtent(), (0, 22, 0, 21, 0, 20))
        self.assertEqual(image.GetDimensions(), self.dims)
        np.testing.assert_allclose(image.GetOrigin(), (-1.0, -1.1, -0.9), rtol=0, atol=TOL)
        np.testing.assert_allclose(image.GetSpacing(), (2.2 / 22, 2.1 / 21, 1.9 / 20),
                                   rtol=0, atol=TOL)
        # The far corner of the grid is the max corner of ModelBounds.
        corner = image.GetPoint(image.GetNumberOfPoints() - 1)
        np.testing.assert_allclose(corner, (1.2, 1.0, 1.0), rtol=0, atol=1e-12)
        scalars = image.GetPointData().GetScalars()
        self.assertEqual(scalars.GetName(), "Metaball")
        self.assertEqual(scalars.GetDataType(), VTK_DOUBLE)
        self.assertEqual(scalars.GetNumberOfTuples(), 23 * 22 * 21)
        info = self.field.GetOutputInformation(0)
        self.assertEqual(info.Get(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT()),
                         (0, 22, 0, 21, 0, 20))

    def test_sample_dimensions_clamped_with_error(self):
        field = vtkMetaballField()
        log = MessageLog(field)
        field.SetSampleDimensions(1, 5, 0)
        self.assertEqual(field.GetSampleDimensions(), (2, 5, 2))
        self.assertEqual(len(log.errors), 1)
        field.SetSampleDimensions(2, 3, 4)
        self.assertEqual(field.GetSampleDimensions(), (2, 3, 4))
        self.assertEqual(len(log.errors), 1)

    def test_non_finite_model_bounds_is_an_error(self):
        field = vtkMetaballField()
        log = MessageLog(field)
        field.SetInputData(make_particles([(0.0, 0.0, 0.0)]))
        field.SetModelBounds(0.0, 1.0, 0.0, math.nan, 0.0, 1.0)
        field.GetExecutive().AddObserver("ErrorEvent", lambda *args: None)
        field.Update()
        self.assertGreaterEqual(len(log.errors), 1)
        self.assertIn("finite", log.errors[0])

    def test_degenerate_axis_is_automatic(self):
        # y has min == max: that axis alone gets the particles' support plus the margin.
        field = vtkMetaballField()
        field.SetInputData(make_particles([(0.0, 0.2, 0.0), (0.1, 0.5, 0.0)]))
        field.SetDefaultRadius(0.25)
        field.SetModelBounds(-1.0, 1.0, 1.0, 1.0, -1.0, 1.0)
        field.SetSampleDimensions(21, 19, 21)
        field.Update()
        image = field.GetOutput()
        b = image.GetBounds()
        self.assertEqual((b[0], b[1], b[4], b[5]), (-1.0, 1.0, -1.0, 1.0))
        h = image.GetSpacing()[1]
        # support [-0.05, 0.75] in 18 - 2 * 4 = 10 inner cells, 4 margin cells each side
        self.assertAlmostEqual(h, 0.08, delta=TOL)
        self.assertAlmostEqual(b[2], -0.05 - 4 * h, delta=TOL)
        self.assertAlmostEqual(b[3], 0.75 + 4 * h, delta=TOL)

    def test_identical_for_any_thread_count(self):
        rng = np.random.default_rng(7)
        n = 300
        centres = rng.uniform(-1.0, 1.0, size=(n, 3))
        poly = make_particles(centres.tolist(), radii=rng.uniform(0.1, 0.5, n).tolist(),
                              weights=rng.uniform(0.5, 1.5, n).tolist())
        self.dims = (40, 41, 42)
        previous = vtkSMPTools.GetBackend()
        results = {}
        try:
            self.assertTrue(vtkSMPTools.SetBackend("STDThread"))
            for threads in (1, 2):
                vtkSMPTools.Initialize(threads)
                results[threads] = values(self.sample(poly))
            vtkSMPTools.SetBackend("Sequential")
            results["sequential"] = values(self.sample(poly))
        finally:
            vtkSMPTools.SetBackend(previous)
        self.assertTrue(np.array_equal(results[1], results[2]))
        self.assertTrue(np.array_equal(results[1], results["sequential"]))
        image = self.field.GetOutput()
        np.testing.assert_allclose(
            results[2], metaball(grid_points(image), poly_centres(poly), poly_array(poly, "Radius"),
                                 poly_array(poly, "Weight"), 0.3), rtol=0, atol=TOL)

    def test_empty_input_gives_minus_threshold(self):
        image = self.sample(make_particles([]), threshold=0.25)
        f = values(image)
        self.assertEqual(len(f), 23 * 22 * 21)
        self.assertTrue(np.all(f == -0.25))
        self.assertEqual(len(self.log.warnings), 1)

    def test_no_input_gives_minus_threshold(self):
        field = vtkMetaballField()
        log = MessageLog(field)
        field.SetSampleDimensions(5, 6, 7)
        field.SetThreshold(0.4)
        field.Update()
        f = values(field.GetOutput())
        self.assertEqual(len(f), 5 * 6 * 7)
        self.assertTrue(np.all(f == -0.4))
        self.assertEqual(len(log.warnings), 1)

    def test_bad_particles_are_skipped_with_one_warning_each_kind(self):
        good = (0.1, 0.0, 0.0)
        nan = float("nan")
        poly = make_particles([good, (0.0, 0.2, 0.0), (nan, 0.0, 0.0), (0.0, -0.2, 0.0)],
                              radii=[0.6, -1.0, 0.6, 0.0])
        image = self.sample(poly)
        expected = metaball(grid_points(image), [good], [0.6], [1.0], 0.3)
        f = values(image)
        self.assertFalse(np.isnan(f).any())
        np.testing.assert_allclose(f, expected, rtol=0, atol=TOL)
        self.assertEqual(len(self.log.warnings), 2)
        self.assertEqual(sum("radius" in w for w in self.log.warnings), 1)
        self.assertEqual(sum("position" in w for w in self.log.warnings), 1)

    def test_particles_far_outside_the_grid(self):
        poly = make_particles([(1e300, 0.0, 0.0), (0.0, -5.0, 0.0), (0.0, 0.0, 0.0)],
                              radii=[1e299, 1.0, 0.5])
        image = self.sample(poly)
        expected = metaball(grid_points(image), [(0.0, 0.0, 0.0)], [0.5], [1.0], 0.3)
        np.testing.assert_allclose(values(image), expected, rtol=0, atol=TOL)

    def test_explicit_bounds_are_the_grid(self):
        # Explicit bounds: the corners are grid points, whatever the particles (unchanged).
        image = self.sample(make_particles([(5.0, 5.0, 5.0)]))
        self.assertEqual(image.GetOrigin(), (self.bounds[0], self.bounds[2], self.bounds[4]))
        self.assertEqual(image.GetSpacing(), tuple(
            (self.bounds[2 * a + 1] - self.bounds[2 * a]) / (self.dims[a] - 1) for a in range(3)))
        self.assertEqual(image.GetDimensions(), self.dims)

    def test_sample_spacing(self):
        # Uniform spacing: the fewest points covering the box, centred on it.
        field = vtkMetaballField()
        field.SetInputData(make_particles([(0.0, 0.0, 0.0)]))
        field.SetModelBounds(0.0, 1.0, 0.0, 0.5, 0.0, 0.33)
        field.SetSampleSpacing(0.1)
        field.Update()
        image = field.GetOutput()
        self.assertEqual(image.GetDimensions(), (11, 6, 5))
        self.assertEqual(image.GetSpacing(), (0.1, 0.1, 0.1))
        np.testing.assert_allclose(image.GetOrigin(), (0.0, 0.0, 0.165 - 0.2), rtol=0, atol=TOL)

    def test_automatic_bounds_over_all_time_steps(self):
        # The rotation scene's balls sweep a circle: the automatic box holds every ball's
        # support at every time step (their union), plus 4 cells, and is the same at every time.
        source = vtkPaperSceneSource()
        source.SetSceneToRotation()
        source.SetFramesPerRevolution(12)
        source.SetRevolutions(1.0)
        field = vtkMetaballField()
        field.SetInputConnection(source.GetOutputPort())
        field.SetSampleSpacing(0.05)
        support = np.array([np.inf, -np.inf] * 3)
        for k in range(13):
            source.UpdateTimeStep(k / 12.0)
            out = source.GetOutput()
            x = vtk_to_numpy(out.GetPoints().GetData())
            r = vtk_to_numpy(out.GetPointData().GetArray("Radius"))[:, None]
            support[0::2] = np.minimum(support[0::2], (x - r).min(0))
            support[1::2] = np.maximum(support[1::2], (x + r).max(0))
        grids = set()
        for t in (0.5, 0.0, 0.25):
            field.UpdateTimeStep(t)
            image = field.GetOutput()
            grids.add((image.GetOrigin(), image.GetDimensions(), image.GetSpacing()))
        self.assertEqual(len(grids), 1)
        b = np.array(image.GetBounds())
        margin = 4 * 0.05
        np.testing.assert_array_less(b[0::2], support[0::2] - margin + 1e-9)
        np.testing.assert_array_less(support[1::2] + margin - 1e-9, b[1::2])
        # centred, at most one cell more than needed
        np.testing.assert_array_less(b[1::2] - b[0::2], support[1::2] - support[0::2] +
                                     2 * margin + 0.05 + 1e-9)
        np.testing.assert_allclose(0.5 * (b[0::2] + b[1::2]),
                                   0.5 * (support[0::2] + support[1::2]), rtol=0, atol=1e-12)
        # f = -T on the grid's faces: no ball reaches them at any time
        for t in np.arange(13) / 12.0:
            field.UpdateTimeStep(t)
            f = values(field.GetOutput()).reshape(field.GetOutput().GetDimensions()[::-1])
            for face in (f[0], f[-1], f[:, 0], f[:, -1], f[:, :, 0], f[:, :, -1]):
                self.assertEqual(face.max(), -0.3)

    def test_automatic_bounds_without_particles(self):
        field = vtkMetaballField()
        log = MessageLog(field)
        field.SetInputData(make_particles([]))
        field.SetSampleDimensions(5, 5, 5)
        field.Update()
        self.assertEqual(field.GetOutput().GetBounds(), (-1.0, 1.0, -1.0, 1.0, -1.0, 1.0))
        self.assertTrue(any("Automatic bounds" in w for w in log.warnings), log.warnings)

    def test_temporal_input_moves_the_field(self):
        source, field = rotation_field()
        field.UpdateInformation()
        steps = field.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
        self.assertEqual(len(steps), 13)
        np.testing.assert_allclose(steps, np.arange(13) / 12.0, rtol=0, atol=TOL)
        self.assertEqual(
            field.GetOutputInformation(0).Get(vtkStreamingDemandDrivenPipeline.TIME_RANGE()),
            (0.0, 1.0))

        # The three balls of paper Fig. 6 at time 0 (radius 0.5 circle, 90/210/330 degrees).
        initial = [(0.5 * math.cos(math.radians(a)), 0.5 * math.sin(math.radians(a)), 0.0)
                   for a in (90.0, 210.0, 330.0)]
        fields = {}
        for t in (0.0, 0.25, 0.37, 1.0 / 6.0):
            field.UpdateTimeStep(t)
            image = field.GetOutput()
            self.assertAlmostEqual(image.GetInformation().Get(image.DATA_TIME_STEP()), t,
                                   delta=0.0)
            moved = []
            for x0 in initial:
                x = [0.0, 0.0, 0.0]
                source.TransformPoint(t, x0, x)
                moved.append(x)
            fields[t] = values(image)
            np.testing.assert_allclose(
                fields[t], metaball(grid_points(image), moved, [1.0] * 3, [1.0] * 3, 0.3),
                rtol=0, atol=TOL)
        # The field really moves (a 90 degree turn of a 3-fold symmetric blob is no symmetry).
        self.assertGreater(np.max(np.abs(fields[0.25] - fields[0.0])), 0.1)

    def test_next_frame_never_overwrites_an_array_still_held(self):
        # The filter reuses its last output's array for the next frame when nobody else holds
        # it: an array kept downstream must keep its frame, and a reused one must hold exactly
        # what a fresh filter computes.
        def fresh(t):
            source, field = rotation_field()
            field.UpdateTimeStep(t)
            return values(field.GetOutput())

        for release in (False, True):
            source, field = rotation_field()
            field.SetReleaseDataFlag(release)
            field.UpdateTimeStep(0.0)
            held = field.GetOutput().GetPointData().GetArray("Metaball")
            first = vtk_to_numpy(held).copy()
            field.UpdateTimeStep(0.25)
            self.assertTrue(np.array_equal(vtk_to_numpy(held), first))
            self.assertTrue(np.array_equal(values(field.GetOutput()), fresh(0.25)))
            del held
            for t in (0.37, 0.5, 0.0):
                field.UpdateTimeStep(t)
                self.assertTrue(np.array_equal(values(field.GetOutput()), fresh(t)), (release, t))
            self.assertTrue(np.array_equal(values(field.GetOutput()), first))


def poly_centres(poly):
    return vtk_to_numpy(poly.GetPoints().GetData())


def poly_array(poly, name):
    return vtk_to_numpy(poly.GetPointData().GetArray(name))


if __name__ == "__main__":
    unittest.main()
