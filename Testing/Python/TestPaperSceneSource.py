"""Tests of vtkPaperSceneSource: the paper's Section 4 scenes and their exact rigid motion.

Run: PYTHONPATH=<build>/lib/python3.11/site-packages /usr/bin/python3 TestPaperSceneSource.py
"""
import math
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP

from surfacetracking import vtkPaperSceneSource

TOL = 1e-12
SCENES = {
    "Translation": vtkPaperSceneSource.TRANSLATION,
    "Rotation": vtkPaperSceneSource.ROTATION,
    "Orbit": vtkPaperSceneSource.ORBIT,
    "FusedRotation": vtkPaperSceneSource.FUSED_ROTATION,
    "Screw": vtkPaperSceneSource.SCREW,
}
TIMES = (0.0, 0.1, 0.37, 1.0, 1.0 / 3.0, 2.5, 2.999, -0.2)


def particles(source, t=None):
    """(#balls by 3 centres, radii, weights) of the source's output at time t (None: no time)."""
    if t is None:
        source.Update()
    else:
        source.UpdateTimeStep(t)
    out = source.GetOutput()
    centres = vtk_to_numpy(out.GetPoints().GetData()).copy()
    radii = vtk_to_numpy(out.GetPointData().GetArray("Radius")).copy()
    weights = vtk_to_numpy(out.GetPointData().GetArray("Weight")).copy()
    return centres, radii, weights


def rigid_motion(source, t):
    rotation = [0.0] * 9
    translation = [0.0] * 3
    source.GetRigidMotion(t, rotation, translation)
    return np.array(rotation).reshape(3, 3), np.array(translation)


def make_source(scene, sigma=1.0, frames=120, revolutions=3.0):
    source = vtkPaperSceneSource()
    source.SetScene(scene)
    source.SetBallRadius(sigma)
    source.SetFramesPerRevolution(frames)
    source.SetRevolutions(revolutions)
    return source


def on_circle(rho, degrees):
    return [(rho * math.cos(math.radians(a)), rho * math.sin(math.radians(a)), 0.0)
            for a in degrees]


class TestPaperSceneSource(unittest.TestCase):
    def test_defaults(self):
        source = vtkPaperSceneSource()
        self.assertEqual(source.GetScene(), vtkPaperSceneSource.ROTATION)
        self.assertEqual(source.GetSceneAsString(), "Rotation")
        self.assertEqual(source.GetBallRadius(), 1.0)
        self.assertEqual(source.GetCircleRadius(), 0.5)
        self.assertEqual(source.GetTranslationSpeed(), 0.5)
        self.assertEqual(source.GetFramesPerRevolution(), 120)
        self.assertEqual(source.GetRevolutions(), 3.0)
        self.assertEqual(source.GetNumberOfInputPorts(), 0)

    def test_scene_setters(self):
        source = vtkPaperSceneSource()
        for setter, name in ((source.SetSceneToTranslation, "Translation"),
                             (source.SetSceneToRotation, "Rotation"),
                             (source.SetSceneToOrbit, "Orbit"),
                             (source.SetSceneToFusedRotation, "FusedRotation"),
                             (source.SetSceneToScrew, "Screw")):
            setter()
            self.assertEqual(source.GetScene(), SCENES[name])
            self.assertEqual(source.GetSceneAsString(), name)

    def test_scene_names(self):
        # The short names the CLI and the viewer accept, and their titles.
        names = ["translation", "rotation", "orbit", "fused", "screw"]
        for scene, name in enumerate(names):
            self.assertEqual(vtkPaperSceneSource.GetSceneName(scene), name)
            self.assertEqual(vtkPaperSceneSource.GetSceneFromName(name), scene)
        self.assertEqual(vtkPaperSceneSource.GetSceneTitle(vtkPaperSceneSource.ROTATION),
                         "three-ball rotation")
        for bad in (-1, len(names)):
            self.assertIsNone(vtkPaperSceneSource.GetSceneName(bad))
            self.assertIsNone(vtkPaperSceneSource.GetSceneTitle(bad))
        self.assertEqual(vtkPaperSceneSource.GetSceneFromName("Rotation"), -1)

    def test_time_steps(self):
        source = vtkPaperSceneSource()
        source.UpdateInformation()
        info = source.GetOutputInformation(0)
        steps = info.Get(SDDP.TIME_STEPS())
        self.assertEqual(len(steps), 361)
        self.assertEqual(source.GetNumberOfTimeSteps(), 361)
        np.testing.assert_allclose(steps, np.arange(361) / 120.0, rtol=0, atol=TOL)
        self.assertEqual(info.Get(SDDP.TIME_RANGE()), (0.0, 3.0))

        source.SetFramesPerRevolution(7)
        source.SetRevolutions(1.3)  # round(9.1) + 1 = 10 steps
        source.UpdateInformation()
        steps = info.Get(SDDP.TIME_STEPS())
        self.assertEqual(len(steps), 10)
        self.assertEqual(source.GetNumberOfTimeSteps(), 10)
        np.testing.assert_allclose(steps, np.arange(10) / 7.0, rtol=0, atol=TOL)
        np.testing.assert_allclose(info.Get(SDDP.TIME_RANGE()), (0.0, 9.0 / 7.0), rtol=0,
                                   atol=TOL)

    def test_output_structure_and_time(self):
        for scene in SCENES.values():
            source = make_source(scene)
            centres, radii, weights = particles(source, 0.123)
            out = source.GetOutput()
            n = len(centres)
            self.assertEqual(out.GetNumberOfVerts(), n)
            self.assertEqual(out.GetNumberOfCells(), n)
            ids = [out.GetCell(i).GetPointId(0) for i in range(n)]
            self.assertEqual(sorted(ids), list(range(n)))
            self.assertEqual(out.GetInformation().Get(out.DATA_TIME_STEP()), 0.123)
            self.assertEqual(out.GetPointData().GetArray("Radius").GetDataTypeAsString(),
                             "double")
            self.assertEqual(out.GetPointData().GetArray("Weight").GetDataTypeAsString(),
                             "double")

    def test_no_time_requested_is_time_zero(self):
        for scene in SCENES.values():
            requested = particles(make_source(scene), 0.0)[0]
            unrequested = particles(make_source(scene))[0]
            np.testing.assert_allclose(unrequested, requested, rtol=0, atol=0)

    def test_initial_configurations(self):
        sigma = 1.7
        expected = {
            "Translation": ([(-0.5, 0.0, 0.0)], [1.0], [1.0]),
            "Rotation": (on_circle(0.5, (90, 210, 330)), [1.0] * 3, [1.0] * 3),
            "Orbit": ([(0.5, 0.0, 0.0)], [1.0], [1.0]),
            "FusedRotation": (on_circle(0.4, (90, 210, 330)), [1.0] * 3, [1.0] * 3),
            "Screw": ([(0.45, 0, 0), (-0.25, 0.4, 0.1), (-0.2, -0.35, -0.1), (0.05, 0.05, 0.45)],
                      [1.0, 0.8, 0.9, 0.7], [1.0, 0.8, 1.2, 0.9]),
        }
        for name, (centres, radii, weights) in expected.items():
            with self.subTest(scene=name):
                c, r, w = particles(make_source(SCENES[name], sigma), 0.0)
                np.testing.assert_allclose(c, sigma * np.array(centres), rtol=0, atol=TOL)
                np.testing.assert_allclose(r, sigma * np.array(radii), rtol=0, atol=TOL)
                np.testing.assert_allclose(w, weights, rtol=0, atol=TOL)

    def test_circle_radius_parameter(self):
        source = make_source(vtkPaperSceneSource.ORBIT, sigma=2.0)
        source.SetCircleRadius(0.3)
        np.testing.assert_allclose(particles(source, 0.0)[0], [(0.6, 0.0, 0.0)], rtol=0, atol=TOL)
        source.SetSceneToFusedRotation()
        np.testing.assert_allclose(particles(source, 0.0)[0],
                                   2.0 * np.array(on_circle(0.24, (90, 210, 330))),
                                   rtol=0, atol=TOL)

    def test_positions_follow_rigid_motion(self):
        for name, scene in SCENES.items():
            source = make_source(scene, sigma=1.3)
            c0, r0, w0 = particles(source, 0.0)
            for t in TIMES:
                with self.subTest(scene=name, t=t):
                    c, r, w = particles(source, t)
                    rotation, translation = rigid_motion(source, t)
                    np.testing.assert_allclose(c, c0 @ rotation.T + translation, rtol=0, atol=TOL)
                    np.testing.assert_array_equal(r, r0)
                    np.testing.assert_array_equal(w, w0)
                    for x0, x in zip(c0, c):
                        moved = [0.0, 0.0, 0.0]
                        source.TransformPoint(t, x0.tolist(), moved)
                        np.testing.assert_allclose(moved, x, rtol=0, atol=TOL)

    def test_transform_points(self):
        rng = np.random.default_rng(3)
        initial = vtkPoints()
        initial.SetDataTypeToDouble()
        x0 = rng.uniform(-2, 2, size=(50, 3))
        for p in x0:
            initial.InsertNextPoint(p.tolist())
        moved = vtkPoints()
        moved.SetDataTypeToDouble()
        moved.SetNumberOfPoints(3)  # resized by TransformPoints
        for name, scene in SCENES.items():
            source = make_source(scene, sigma=0.9)
            for t in (0.3, 1.75):
                with self.subTest(scene=name, t=t):
                    source.TransformPoints(t, initial, moved)
                    self.assertEqual(moved.GetNumberOfPoints(), 50)
                    rotation, translation = rigid_motion(source, t)
                    np.testing.assert_allclose(vtk_to_numpy(moved.GetData()),
                                               x0 @ rotation.T + translation, rtol=0, atol=TOL)
                    # In place: moved may be initial.
                    inplace = vtkPoints()
                    inplace.SetDataTypeToDouble()  # DeepCopy keeps the target's type
                    inplace.DeepCopy(initial)
                    source.TransformPoints(t, inplace, inplace)
                    np.testing.assert_array_equal(vtk_to_numpy(inplace.GetData()),
                                                  vtk_to_numpy(moved.GetData()))

    def test_rotation_is_proper_orthonormal(self):
        for name, scene in SCENES.items():
            source = make_source(scene)
            for t in TIMES:
                with self.subTest(scene=name, t=t):
                    rotation, _ = rigid_motion(source, t)
                    np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), rtol=0, atol=TOL)
                    self.assertAlmostEqual(np.linalg.det(rotation), 1.0, delta=TOL)

    def test_rotation_returns_after_each_revolution(self):
        source = make_source(vtkPaperSceneSource.ROTATION)
        start = particles(source, 0.0)[0]
        for t in (1.0, 2.0, 3.0):
            np.testing.assert_allclose(particles(source, t)[0], start, rtol=0, atol=TOL)
        # Not back in between: a third of a revolution permutes the balls, a quarter does not.
        quarter = particles(source, 0.25)[0]
        self.assertGreater(np.max(np.abs(quarter - start)), 0.1)

    def test_rotation_is_counter_clockwise_about_z(self):
        source = make_source(vtkPaperSceneSource.ROTATION)
        # A quarter revolution takes the ball at 90 degrees to 180 degrees.
        np.testing.assert_allclose(particles(source, 0.25)[0],
                                   on_circle(0.5, (180, 300, 420)), rtol=0, atol=TOL)
        orbit = make_source(vtkPaperSceneSource.ORBIT)
        np.testing.assert_allclose(particles(orbit, 0.25)[0], [(0.0, 0.5, 0.0)], rtol=0, atol=TOL)
        np.testing.assert_allclose(particles(orbit, 0.5)[0], [(-0.5, 0.0, 0.0)], rtol=0, atol=TOL)
        # A lone ball's spin is invisible: its material translates with the centre.
        rotation, translation = rigid_motion(orbit, 0.25)
        np.testing.assert_array_equal(rotation, np.eye(3))
        np.testing.assert_allclose(translation, [-0.5, 0.5, 0.0], rtol=0, atol=TOL)

    def test_translation_moves_by_speed_times_time(self):
        sigma = 2.0
        source = make_source(vtkPaperSceneSource.TRANSLATION, sigma=sigma)
        source.SetTranslationSpeed(0.7)
        start = particles(source, 0.0)[0]
        np.testing.assert_allclose(start, [(-0.5 * sigma, 0.0, 0.0)], rtol=0, atol=TOL)
        for t in TIMES:
            np.testing.assert_allclose(particles(source, t)[0] - start,
                                       [(0.7 * sigma * t, 0.0, 0.0)], rtol=0, atol=TOL)
            rotation, translation = rigid_motion(source, t)
            np.testing.assert_array_equal(rotation, np.eye(3))
        self.assertEqual(make_source(vtkPaperSceneSource.TRANSLATION).GetTranslationSpeed(), 0.5)

    def test_screw_motion(self):
        source = make_source(vtkPaperSceneSource.SCREW, sigma=1.5)
        start = particles(source, 0.0)[0]
        half = particles(source, 0.5)[0]
        # Half a revolution: (x, y) -> (-x, -y), and z rises by 0.2 sigma per unit time.
        expected = start * np.array([-1.0, -1.0, 1.0]) + np.array([0.0, 0.0, 0.1 * 1.5])
        np.testing.assert_allclose(half, expected, rtol=0, atol=TOL)
        whole = particles(source, 2.0)[0]
        np.testing.assert_allclose(whole, start + np.array([0.0, 0.0, 0.4 * 1.5]), rtol=0,
                                   atol=TOL)

    def test_suggested_bounds_contain_support(self):
        for name, scene in SCENES.items():
            for sigma in (1.0, 1.5):
                with self.subTest(scene=name, sigma=sigma):
                    source = make_source(scene, sigma=sigma, frames=24, revolutions=3.0)
                    bounds = [0.0] * 6
                    source.GetSuggestedBounds(bounds)
                    lo = np.array(bounds[0::2])
                    hi = np.array(bounds[1::2])
                    source.UpdateInformation()
                    steps = source.GetOutputInformation(0).Get(SDDP.TIME_STEPS())
                    reach_lo = np.full(3, np.inf)
                    reach_hi = np.full(3, -np.inf)
                    for t in steps:
                        c, r, _ = particles(source, t)
                        reach_lo = np.minimum(reach_lo, (c - r[:, None]).min(axis=0))
                        reach_hi = np.maximum(reach_hi, (c + r[:, None]).max(axis=0))
                    # Contains the support, padded by 0.1 sigma ...
                    self.assertTrue(np.all(lo <= reach_lo - 0.1 * sigma + TOL), (lo, reach_lo))
                    self.assertTrue(np.all(hi >= reach_hi + 0.1 * sigma - TOL), (hi, reach_hi))
                    # ... and not much more (24 frames per revolution sample the circle finely).
                    self.assertTrue(np.all(lo >= reach_lo - 0.15 * sigma), (lo, reach_lo))
                    self.assertTrue(np.all(hi <= reach_hi + 0.15 * sigma), (hi, reach_hi))

    def test_suggested_threshold(self):
        for name, scene in SCENES.items():
            expected = 0.8 if name == "FusedRotation" else 0.3
            self.assertEqual(make_source(scene).GetSuggestedThreshold(), expected)


if __name__ == "__main__":
    unittest.main()
