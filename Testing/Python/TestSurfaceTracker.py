"""vtkSurfaceTracker through the VTK pipeline: output arrays and pass-through, accuracy on the
paper's analytic motions, the temporal cache, threads, invariance, and bad input."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tracking_test_utils import (FunctionImageSource, Messages, ScenePipeline, metaball)  # noqa: E402

from vtkmodules.vtkCommonCore import vtkCommand, vtkIntArray, vtkSMPTools  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D  # noqa: E402
from vtkmodules.vtkImagingCore import vtkImageShiftScale  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402

from surfacetracking import vtkPaperSceneSource, vtkSurfaceTracker  # noqa: E402

ADDED_ARRAYS = {'Velocity': 3, 'NormalSpeed': 1, 'Residual': 1, 'Determinacy': 1,
                'SurfaceDistance': 1, 'FairingDisplacement': 1, 'Displacement': 3, 'Status': 1}


def point_array(poly, name):
    return vtk_to_numpy(poly.GetPointData().GetArray(name))


def points(poly):
    return vtk_to_numpy(poly.GetPoints().GetData()).copy()


def assert_all_finite(test, poly):
    test.assertTrue(np.isfinite(points(poly)).all(), 'non-finite output points')
    pd = poly.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        v = vtk_to_numpy(pd.GetArray(i))
        if pd.GetArrayName(i) == 'SurfaceDistance':
            v = np.where(np.isnan(v), 0.0, v)  # NaN where it cannot be computed (never +-inf)
        test.assertTrue(np.isfinite(v).all(), 'non-finite values in ' + pd.GetArrayName(i))


class OutputTest(unittest.TestCase):
    def test_arrays_and_pass_through(self):
        p = ScenePipeline(vtkPaperSceneSource.ROTATION, grid=32, frames=24, revolutions=0.25)
        p.field.UpdateTimeStep(0.0)
        contour = vtkFlyingEdges3D()
        contour.SetInputData(p.field.GetOutput())
        contour.SetValue(0, 0.0)
        contour.Update()
        mesh = vtkPolyData()
        mesh.DeepCopy(contour.GetOutput())
        n, ncells = mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()
        labels = vtkIntArray()
        labels.SetName('Label')
        labels.SetNumberOfTuples(n)
        for i in range(n):
            labels.SetValue(i, (i * 7) % 13)
        mesh.GetPointData().AddArray(labels)
        faces = vtkIntArray()
        faces.SetName('FaceId')
        faces.SetNumberOfTuples(ncells)
        for i in range(ncells):
            faces.SetValue(i, i)
        mesh.GetCellData().AddArray(faces)
        p.tracker.SetSurfaceData(mesh)
        p.tracker.UpdateTimeStep(0.25)
        out = p.tracker.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), n)
        self.assertEqual(out.GetNumberOfCells(), ncells)
        np.testing.assert_array_equal(point_array(out, 'Label'), vtk_to_numpy(labels))
        np.testing.assert_array_equal(vtk_to_numpy(out.GetCellData().GetArray('FaceId')),
                                      np.arange(ncells))
        # Same cells, in the same order.
        np.testing.assert_array_equal(vtk_to_numpy(out.GetPolys().GetConnectivityArray()),
                                      vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()))
        for name, comps in ADDED_ARRAYS.items():
            arr = out.GetPointData().GetArray(name)
            self.assertIsNotNone(arr, name)
            self.assertEqual(arr.GetNumberOfComponents(), comps, name)
            self.assertEqual(arr.GetNumberOfTuples(), n, name)
        det = point_array(out, 'Determinacy')
        self.assertTrue(((det >= 0) & (det <= 1)).all())
        self.assertTrue(set(np.unique(point_array(out, 'Status'))) <= {0, 1, 2, 3})
        self.assertAlmostEqual(out.GetFieldData().GetArray('TrackedTime').GetValue(0), 0.25)
        self.assertLess(np.abs(point_array(out, 'SurfaceDistance')).max(), 1e-6 * p.spacing)
        np.testing.assert_allclose(point_array(out, 'Displacement'), points(out) - points(mesh),
                                   atol=1e-12)
        # NormalSpeed is the velocity along the outward normal, -grad f / |grad f|.
        self.assertTrue(np.abs(point_array(out, 'NormalSpeed')).max() > 0)
        assert_all_finite(self, out)

    def test_default_mesh_is_the_contour_of_the_first_frame(self):
        p = ScenePipeline(vtkPaperSceneSource.ROTATION, grid=32, frames=24, revolutions=0.25)
        p.tracker.UpdateTimeStep(0.0)
        p.field.UpdateTimeStep(0.0)
        contour = vtkFlyingEdges3D()
        contour.SetInputData(p.field.GetOutput())
        contour.SetValue(0, 0.0)
        contour.Update()
        self.assertEqual(p.tracker.GetOutput().GetNumberOfPoints(),
                         contour.GetOutput().GetNumberOfPoints())
        np.testing.assert_allclose(points(p.tracker.GetOutput()), points(contour.GetOutput()),
                                   atol=0.05 * p.spacing)

    def test_output_time_steps(self):
        p = ScenePipeline(vtkPaperSceneSource.ROTATION, grid=32, frames=8, revolutions=1)
        p.tracker.SetStartTime(0.25)
        p.tracker.UpdateInformation()
        steps = p.tracker.GetOutputInformation(0).Get(SDDP.TIME_STEPS())
        np.testing.assert_allclose(steps, [k / 8 for k in range(2, 9)])
        p.tracker.UpdateTimeStep(0.25)
        self.assertLess(np.abs(point_array(p.tracker.GetOutput(), 'Displacement')).max(),
                        0.05 * p.spacing)


class NamesTest(unittest.TestCase):
    def test_velocity_method_names(self):
        # The short names the CLI and the viewer accept, and their titles.
        names = ["normal", "total", "curvature", "rigid", "band"]
        titles = ["normal velocity", "total velocity", "curvature invariance", "rigid completion",
                  "band flow"]
        for method, (name, title) in enumerate(zip(names, titles)):
            self.assertEqual(vtkSurfaceTracker.GetVelocityMethodName(method), name)
            self.assertEqual(vtkSurfaceTracker.GetVelocityMethodTitle(method), title)
            self.assertEqual(vtkSurfaceTracker.GetVelocityMethodFromName(name), method)
        for bad in (-1, len(names)):
            self.assertIsNone(vtkSurfaceTracker.GetVelocityMethodName(bad))
        self.assertEqual(vtkSurfaceTracker.GetVelocityMethodFromName("rigid completion"), -1)


class PluginXmlTest(unittest.TestCase):
    def test_xml_defaults_are_the_classes_defaults(self):
        # The plugin's default_values are a copy of the classes' defaults (vtkSurfaceTracker's are
        # the core's TrackerOptions): every numeric property of each proxy must agree with a new
        # object's getter.
        import xml.etree.ElementTree as ET
        import surfacetracking
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'Plugin',
                            'SurfaceTracking', 'SurfaceTracking.xml')
        checked = 0
        for proxy in ET.parse(path).iter('SourceProxy'):
            obj = getattr(surfacetracking, proxy.get('class'))()
            for prop in proxy:
                if (prop.tag not in ('IntVectorProperty', 'DoubleVectorProperty')
                        or prop.get('default_values') is None
                        or prop.get('information_only') == '1'):
                    continue
                name = proxy.get('class') + '.' + prop.get('command')
                getter = getattr(obj, 'G' + prop.get('command')[1:], None)
                self.assertIsNotNone(getter, name + ' has no getter')
                got = getter()
                got = list(got) if isinstance(got, (tuple, list)) else [got]
                want = [float(v) for v in prop.get('default_values').split()]
                self.assertEqual([float(v) for v in got], want, name)
                checked += 1
        self.assertGreaterEqual(checked, 26)


class AccuracyTest(unittest.TestCase):
    """Mean error over all frames against the exact rigid motion of the scene: the velocity
    methods' accuracy, so with TopologyChange off whatever its default (the scenes' topology
    does not change; at fairing 0 the per-vertex methods' crumpled meshes would be partly
    replaced by the contour, which is another thing than their velocity;
    TestSurfaceTrackerRemeshing tests that)."""

    def run_scene(self, scene, method, revolutions, fairing=10, grid=40, frames=48):
        p = ScenePipeline(scene, grid=grid, frames=frames, revolutions=revolutions)
        p.tracker.SetVelocityMethod(method)
        p.tracker.SetFairingIterations(fairing)
        p.tracker.SetTopologyChange(False)
        errors, _ = p.errors_over_time(revolutions)
        return errors.mean() / p.spacing

    def test_translation(self):
        scene = vtkPaperSceneSource.TRANSLATION
        normal = self.run_scene(scene, vtkSurfaceTracker.NORMAL_VELOCITY, 1.0)
        total = self.run_scene(scene, vtkSurfaceTracker.TOTAL_VELOCITY, 1.0)
        curvature = self.run_scene(scene, vtkSurfaceTracker.CURVATURE_INVARIANCE, 1.0)
        print(f'\ntranslation, mean error / grid spacing: normal {normal:.4f}, '
              f'total {total:.4f}, curvature {curvature:.4f}')
        # Measured 2.5, 0.003, 0.003 (40^3 grid, 48 frames, fairing 10).
        self.assertLess(total, 0.01)
        self.assertLess(curvature, 0.01)
        self.assertGreater(normal, 1.0)

    def test_rigid_motion_of_an_asymmetric_cluster(self):
        scene = vtkPaperSceneSource.SCREW
        total = self.run_scene(scene, vtkSurfaceTracker.TOTAL_VELOCITY, 0.5, fairing=0)
        curvature = self.run_scene(scene, vtkSurfaceTracker.CURVATURE_INVARIANCE, 0.5, fairing=0)
        print(f'\nscrew motion, mean error / grid spacing: total {total:.3f}, '
              f'curvature {curvature:.3f}')
        # Measured 7.7 and 3.2.
        self.assertLess(curvature, 0.5 * total)

    def run_rigid(self, scene, method, revolutions=0.25):
        """Mean error over frames in % of the ball radius, 120 frames per revolution."""
        p = ScenePipeline(scene, grid=40, frames=120, revolutions=revolutions)
        p.tracker.SetVelocityMethod(method)
        p.tracker.SetFairingIterations(0)
        p.tracker.SetTopologyChange(False)  # the velocity's accuracy (see the class)
        errors, _ = p.errors_over_time(revolutions)
        return 100 * errors.mean()

    def test_rigid_completion_tracks_what_per_vertex_rows_cannot(self):
        rigid = vtkSurfaceTracker.RIGID_COMPLETION
        curvature = vtkSurfaceTracker.CURVATURE_INVARIANCE
        rotation = {m: self.run_rigid(vtkPaperSceneSource.ROTATION, m) for m in (curvature, rigid)}
        screw = {m: self.run_rigid(vtkPaperSceneSource.SCREW, m) for m in (curvature, rigid)}
        orbit = self.run_rigid(vtkPaperSceneSource.ORBIT, rigid)
        print(f'\nquarter revolution, mean error % of the ball radius: rotation curvature '
              f'{rotation[curvature]:.2f}, rigid {rotation[rigid]:.2f}; screw curvature '
              f'{screw[curvature]:.2f}, rigid {screw[rigid]:.2f}; orbit rigid {orbit:.3f}')
        # Measured (40^3 grid, fairing 0): rotation 15.8 vs 0.74, screw 16.3 vs 1.01, orbit 0.032.
        self.assertLess(rotation[rigid], 1.0)
        self.assertLess(rotation[rigid], 0.1 * rotation[curvature])
        self.assertLess(screw[rigid], 2.0)
        self.assertLess(screw[rigid], 0.15 * screw[curvature])
        # A lone ball: its invisible spin must not be invented.
        self.assertLess(orbit, 0.1)

    def test_band_flow_iterations_converge(self):
        """BandFlowIterations reaches band flow's fit: one Gauss-Newton iteration leaves the
        linearisation's error, more converge (measured over a quarter revolution of the
        rotation, fairing 0: 0.109, 0.0056, 0.0058, 0.0057 % of the ball radius with 1, 2, 3,
        8 iterations)."""
        errors = {}
        for iterations in (1, 3, 8):
            p = ScenePipeline(vtkPaperSceneSource.ROTATION, grid=40, frames=120, revolutions=0.25)
            p.tracker.SetBandFlowIterations(iterations)
            self.assertEqual(p.tracker.GetBandFlowIterations(), iterations)
            p.tracker.SetFairingIterations(0)
            e, _ = p.errors_over_time(0.25)
            errors[iterations] = 100 * e.mean()
        print('\nband flow, quarter revolution, mean error %% of the radius by iterations: %s'
              % errors)
        self.assertGreater(errors[1], 5 * errors[3])
        self.assertLess(abs(errors[3] - errors[8]), 0.2 * errors[8])
        tracker = vtkSurfaceTracker()
        self.assertEqual(tracker.GetBandFlowIterations(), 3)
        tracker.SetBandFlowIterations(0)
        self.assertEqual(tracker.GetBandFlowIterations(), 1)

    def test_rigid_completion_keeps_translation_exact(self):
        p = ScenePipeline(vtkPaperSceneSource.TRANSLATION, grid=40, frames=48, revolutions=1.0)
        p.tracker.SetVelocityMethodToRigidCompletion()
        errors, _ = p.errors_over_time(1.0)
        self.assertLess(errors.mean() / p.spacing, 0.01)

    def test_formulas_agree(self):
        p = {}
        for formula in (vtkSurfaceTracker.KANATANI, vtkSurfaceTracker.BELYAEV):
            s = ScenePipeline(vtkPaperSceneSource.SCREW, grid=32, frames=24, revolutions=0.25)
            s.tracker.SetCurvatureFormula(formula)
            p[formula] = s.track(0.25)
        np.testing.assert_allclose(p[0], p[1], atol=1e-6)

    def test_mesh_off_the_surface_is_projected(self):
        p = ScenePipeline(vtkPaperSceneSource.TRANSLATION, grid=32, frames=24, revolutions=0.25)
        sphere = vtkSphereSource()
        sphere.SetCenter(-0.5, 0, 0)
        sphere.SetRadius(0.75)  # the surface is at 0.575
        sphere.SetThetaResolution(24)
        sphere.SetPhiResolution(24)
        p.tracker.SetSurfaceConnection(sphere.GetOutputPort())
        p.tracker.UpdateTimeStep(0.0)
        out = p.tracker.GetOutput()
        radius = np.linalg.norm(points(out) - [-0.5, 0, 0], axis=1)
        r_exact = math.sqrt(1 - 0.3 ** (1 / 3))
        self.assertLess(np.abs(radius - r_exact).max(), 1e-3 * p.spacing + 1e-3)
        self.assertLess(np.abs(point_array(out, 'SurfaceDistance')).max(), 1e-6)


class TimeTest(unittest.TestCase):
    def make(self, **kw):
        return ScenePipeline(vtkPaperSceneSource.SCREW, grid=32, frames=16, revolutions=0.5)

    def test_continuing_equals_starting_over(self):
        a = self.make()
        a.track(0.125)
        self.assertEqual(a.tracker.GetCachedTimeIndex(), 2)
        pa = a.track(0.25)
        self.assertEqual(a.tracker.GetCachedTimeIndex(), 4)
        b = self.make()
        pb = b.track(0.25)
        np.testing.assert_array_equal(pa, pb)

    def test_earlier_request_starts_over(self):
        a = self.make()
        a.track(0.25)
        pa = a.track(0.125)
        self.assertEqual(a.tracker.GetCachedTimeIndex(), 2)
        np.testing.assert_array_equal(pa, self.make().track(0.125))

    def test_parameter_change_and_reset_start_over(self):
        a = self.make()
        a.track(0.25)
        a.tracker.SetFairingIterations(3)
        pa = a.track(0.25)
        b = self.make()
        b.tracker.SetFairingIterations(3)
        np.testing.assert_array_equal(pa, b.track(0.25))
        self.assertFalse(np.array_equal(pa, self.make().track(0.25)))
        a.tracker.ResetCache()
        np.testing.assert_array_equal(a.track(0.25), pa)
        # A change upstream (the field's threshold) starts over too.
        a.field.SetThreshold(0.35)
        c = self.make()
        c.tracker.SetFairingIterations(3)
        c.field.SetThreshold(0.35)
        np.testing.assert_array_equal(a.track(0.25), c.track(0.25))

    def test_time_between_steps_snaps_down(self):
        a = self.make()
        a.tracker.UpdateTimeStep(0.2)  # steps are k/16: 0.1875 is the last one at or before 0.2
        self.assertAlmostEqual(
            a.tracker.GetOutput().GetFieldData().GetArray('TrackedTime').GetValue(0), 0.1875)

    def test_progress_and_abort(self):
        a = self.make()
        progress = []

        def on_progress(obj, event):
            progress.append(obj.GetProgress())
            if obj.GetProgress() >= 0.5:
                obj.SetAbortExecute(1)
        a.tracker.AddObserver(vtkCommand.ProgressEvent, on_progress)
        a.tracker.UpdateTimeStep(0.5)
        tracked = a.tracker.GetOutput().GetFieldData().GetArray('TrackedTime').GetValue(0)
        self.assertTrue(progress and max(progress) >= 0.5)
        self.assertTrue(all(np.diff(progress[:-1]) >= 0))
        self.assertLess(tracked, 0.5)
        self.assertGreaterEqual(tracked, 0.25)
        assert_all_finite(self, a.tracker.GetOutput())
        # The partial state is kept: a new request continues to the end.
        a.tracker.SetAbortExecute(0)
        a.tracker.RemoveAllObservers()
        a.tracker.UpdateTimeStep(0.5)
        self.assertAlmostEqual(
            a.tracker.GetOutput().GetFieldData().GetArray('TrackedTime').GetValue(0), 0.5)


class ThreadsTest(unittest.TestCase):
    def test_same_result_for_any_thread_count(self):
        results = []
        smp = vtkSMPTools()
        for backend, threads in (('Sequential', 1), ('STDThread', 1), ('STDThread', 2)):
            smp.SetBackend(backend)
            smp.Initialize(threads)
            p = ScenePipeline(vtkPaperSceneSource.SCREW, grid=32, frames=16, revolutions=0.25)
            results.append(p.track(0.25))
        smp.SetBackend('Sequential')
        for r in results[1:]:
            np.testing.assert_array_equal(results[0], r)


class InvarianceTest(unittest.TestCase):
    def test_field_scaled_by_a_constant(self):
        # Multiplying f by 7 changes only round-off, which the tracking amplifies slowly
        # (measured: 1e-10 after 3 steps, 3e-8 after 6).
        ref = ScenePipeline(vtkPaperSceneSource.SCREW, grid=32, frames=48, revolutions=0.125)
        scaled = ScenePipeline(vtkPaperSceneSource.SCREW, grid=32, frames=48, revolutions=0.125)
        scale = vtkImageShiftScale()
        scale.SetScale(7.0)
        scale.SetOutputScalarTypeToDouble()
        scale.SetInputConnection(scaled.field.GetOutputPort())
        scaled.tracker.SetInputConnection(scale.GetOutputPort())
        np.testing.assert_allclose(ref.track(0.125), scaled.track(0.125), atol=1e-6)
        # ... and the result does depend on the field: a different threshold moves the mesh.
        other = ScenePipeline(vtkPaperSceneSource.SCREW, grid=32, frames=48, revolutions=0.125)
        other.field.SetThreshold(0.32)
        self.assertGreater(np.abs(other.track(0.125)[:100] - ref.track(0.125)[:100]).max(), 1e-3)


def sphere_series(times, **kw):
    """One metaball translating along x: a FunctionImageSource with scalars 'f'."""
    return FunctionImageSource(metaball(lambda t: -0.2 + 0.4 * t, lambda t: 0.0, lambda t: 0.0),
                               times, **kw)


class BadInputTest(unittest.TestCase):
    def tracker_on(self, source):
        tracker = vtkSurfaceTracker()
        tracker.SetInputConnection(source.GetOutputPort())
        return tracker, Messages(tracker)

    def test_missing_array(self):
        src = sphere_series([0, 0.1])
        tracker, msg = self.tracker_on(src)
        tracker.SetInputArrayToProcess(0, 0, 0, 0, 'no_such_array')
        tracker.UpdateTimeStep(0.1)
        self.assertTrue(any("no numeric array named 'no_such_array'" in e for e in msg.errors),
                        msg.errors)
        self.assertEqual(tracker.GetOutput().GetNumberOfPoints(), 0)

    def test_single_time_step_and_static_field(self):
        for times in ([0.0], []):
            src = sphere_series(times)
            tracker, msg = self.tracker_on(src)
            tracker.UpdateTimeStep(1.0)
            out = tracker.GetOutput()
            self.assertGreater(out.GetNumberOfPoints(), 100)
            self.assertTrue(any('single time step' in w for w in msg.warnings), msg.warnings)
            assert_all_finite(self, out)
            self.assertLess(np.abs(point_array(out, 'SurfaceDistance')).max(), 1e-6)

    def test_nan_in_the_field(self):
        def f(x, y, z, t):
            v = metaball(lambda t: -0.2 + 0.4 * t, lambda t: 0, lambda t: 0)(x, y, z, t)
            return np.where((x > 0.1) & (y > 0.1), np.nan, v)
        src = FunctionImageSource(f, [0, 0.1, 0.2])
        tracker, msg = self.tracker_on(src)
        tracker.UpdateTimeStep(0.2)
        out = tracker.GetOutput()
        self.assertTrue(any('non-finite' in w for w in msg.warnings))
        assert_all_finite(self, out)
        self.assertIn(2, point_array(out, 'Status'))

    def test_frame_with_a_different_grid(self):
        def geometry(t):
            return ((32, 32, 32), (-1, -1, -1), (2 / 31,) * 3) if t < 0.15 else \
                ((33, 32, 32), (-1, -1, -1), (2 / 31,) * 3)
        src = sphere_series([0, 0.1, 0.2, 0.3], geometry=geometry)
        tracker, msg = self.tracker_on(src)
        tracker.UpdateTimeStep(0.3)
        out = tracker.GetOutput()
        self.assertTrue(any('different' in e for e in msg.errors), msg.errors)
        self.assertAlmostEqual(out.GetFieldData().GetArray('TrackedTime').GetValue(0), 0.1)
        assert_all_finite(self, out)

    def test_decreasing_times(self):
        src = sphere_series([0, 0.1, 0.05])
        tracker, msg = self.tracker_on(src)
        tracker.UpdateTimeStep(0.05)
        assert_all_finite(self, tracker.GetOutput())

    def test_integer_and_float32_scalars(self):
        for dtype, scale in ((np.int32, 1e6), (np.float32, 1.0)):
            def f(x, y, z, t, scale=scale):
                return scale * metaball(lambda t: -0.2 + 0.4 * t, lambda t: 0, lambda t: 0)(x, y, z, t)
            src = FunctionImageSource(f, [0, 0.1, 0.2], dtype=dtype)
            tracker, msg = self.tracker_on(src)
            tracker.UpdateTimeStep(0.2)
            out = tracker.GetOutput()
            self.assertFalse(msg.errors)
            self.assertGreater(out.GetNumberOfPoints(), 100)
            assert_all_finite(self, out)
            # The ball moved by 0.08 along x.
            disp = point_array(out, 'Displacement')
            self.assertAlmostEqual(float(np.mean(disp[:, 0])), 0.08, delta=0.01)

    def test_empty_and_non_triangle_meshes(self):
        src = sphere_series([0, 0.1])
        tracker, msg = self.tracker_on(src)
        tracker.SetSurfaceData(vtkPolyData())
        tracker.UpdateTimeStep(0.1)
        self.assertEqual(tracker.GetOutput().GetNumberOfPoints(), 0)
        self.assertTrue(msg.warnings)
        msg.clear()
        cube = vtkCubeSource()
        cube.SetCenter(-0.2, 0, 0)
        cube.SetXLength(0.9)
        cube.SetYLength(0.9)
        cube.SetZLength(0.9)
        tracker.SetSurfaceConnection(cube.GetOutputPort())
        tracker.UpdateTimeStep(0.1)
        out = tracker.GetOutput()
        self.assertTrue(any('triangulated' in w for w in msg.warnings), msg.warnings)
        self.assertEqual(out.GetNumberOfCells(), 12)
        self.assertIsNotNone(out.GetPointData().GetArray('Normals'))  # input arrays pass
        assert_all_finite(self, out)

    def test_mesh_in_a_zero_gradient_region(self):
        # The metaball field is constant (-T) outside the ball's support: no gradient there.
        src = sphere_series([0, 0.1, 0.2])
        tracker, msg = self.tracker_on(src)
        sphere = vtkSphereSource()
        sphere.SetCenter(0.75, 0.75, 0.6)  # more than one support radius plus a stencil away
        sphere.SetRadius(0.1)
        tracker.SetSurfaceConnection(sphere.GetOutputPort())
        tracker.UpdateTimeStep(0.2)
        out = tracker.GetOutput()
        self.assertTrue((point_array(out, 'Status') == 2).all())
        np.testing.assert_array_equal(points(out), points(sphere.GetOutput()))
        assert_all_finite(self, out)
        self.assertTrue(np.isnan(point_array(out, 'SurfaceDistance')).all())  # no gradient

    def test_non_finite_mesh_points(self):
        for method in (vtkSurfaceTracker.CURVATURE_INVARIANCE, vtkSurfaceTracker.RIGID_COMPLETION):
            src = sphere_series([0, 0.1, 0.2])
            tracker, msg = self.tracker_on(src)
            tracker.SetVelocityMethod(method)
            sphere = vtkSphereSource()
            sphere.SetCenter(-0.2, 0, 0)
            sphere.SetRadius(0.6)
            sphere.Update()
            mesh = vtkPolyData()
            mesh.DeepCopy(sphere.GetOutput())
            for i in (3, 17):
                mesh.GetPoints().SetPoint(i, float('nan'), 0.0, float('inf'))
            tracker.SetSurfaceData(mesh)
            tracker.UpdateTimeStep(0.2)
            out = tracker.GetOutput()
            self.assertTrue(any('non-finite coordinates' in w for w in msg.warnings), msg.warnings)
            status = point_array(out, 'Status')
            self.assertEqual(status[3], 2)
            self.assertEqual(status[17], 2)
            good = np.isfinite(points(mesh)).all(axis=1)
            self.assertTrue(np.isfinite(points(out)[good]).all())
            pd = out.GetPointData()
            for k in range(pd.GetNumberOfArrays()):
                v = vtk_to_numpy(pd.GetArray(k))
                if pd.GetArrayName(k) == 'SurfaceDistance':
                    # none at a non-finite point (it was 0 there)
                    self.assertTrue(np.isnan(v[~good]).all() and np.isfinite(v[good]).all())
                    continue
                self.assertTrue(np.isfinite(v).all(), pd.GetArrayName(k))
            # The ball moved by 0.08 along x: the finite points followed.
            self.assertAlmostEqual(float(np.mean(point_array(out, 'Displacement')[good, 0])), 0.08,
                                   delta=0.01)

    def test_mesh_partly_outside_the_grid_and_in_zero_gradient(self):
        src = sphere_series([0, 0.1, 0.2])
        tracker, msg = self.tracker_on(src)
        sphere = vtkSphereSource()
        sphere.SetCenter(0.6, 0, 0)  # reaches x = 1.2, beyond the grid's 1.0
        sphere.SetRadius(0.6)
        tracker.SetSurfaceConnection(sphere.GetOutputPort())
        tracker.UpdateTimeStep(0.2)
        out = tracker.GetOutput()
        status = point_array(out, 'Status')
        self.assertIn(1, status)  # OUTSIDE_GRID
        self.assertEqual(out.GetNumberOfPoints(), sphere.GetOutput().GetNumberOfPoints())
        outside = status == 1
        np.testing.assert_array_equal(points(out)[outside], points(sphere.GetOutput())[outside])
        assert_all_finite(self, out)
        self.assertTrue(np.isnan(point_array(out, 'SurfaceDistance')[outside]).all())
        self.assertTrue(any('%d of the %d vertices' % (outside.sum(), len(status)) in w
                            for w in msg.warnings), msg.warnings)


if __name__ == '__main__':
    unittest.main(verbosity=2)
