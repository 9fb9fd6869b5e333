"""The committed tiny SPH scene (Testing/Data/Fluids/tiny, made by
Examples/fluids/make_sph_scenes.py --scenes tiny) and the particle series -> field path:

- the frames: one per 1/25 s, every particle in every frame sorted by id, the `velocity` array
  is the particles' motion (central differences of the positions agree with it), the particles
  stay in their container;
- particle_series.ParticleSeries (plain VTK) and ParaView's vtkPVDReader give the same frames;
- vtkMetaballField's automatic bounds on the series: one walk through the time steps, then one
  read per step; the grid holds every particle's support at every time plus the margin, and is
  the same at every time step.
"""
import json
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "Examples", "fluids"))
import particle_series  # noqa: E402

from surfacetracking import vtkMetaballField  # noqa: E402

TINY = os.path.join(ROOT, "Testing", "Data", "Fluids", "tiny")
PVD = os.path.join(TINY, "particles.pvd")


def arrays(poly):
    return (vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64),
            vtk_to_numpy(poly.GetPointData().GetArray("velocity")).astype(np.float64),
            vtk_to_numpy(poly.GetPointData().GetArray("id")))


class TinyScene(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(TINY, "info.json")) as f:
            cls.info = json.load(f)
        cls.series = particle_series.ParticleSeries(PVD)
        cls.frames = [arrays(cls.series.frame(k)) for k in range(len(cls.series.times))]

    def test_frames_and_ids(self):
        self.assertEqual(len(self.frames), self.info["frames"])
        np.testing.assert_allclose(self.series.times, np.arange(len(self.frames)) / 25.0,
                                   atol=1e-6)
        n = self.info["particles"]
        self.assertTrue(200 <= n <= 1000, n)
        for x, v, ids in self.frames:
            self.assertEqual(len(x), n)
            np.testing.assert_array_equal(ids, np.arange(n))  # sorted by id, none lost

    def test_velocity_is_the_motion(self):
        # central differences of the positions against the mean of the two frames' velocities
        # (both second order in the frame step): agreement to a few % of the speed
        dt = 1.0 / 25.0
        errors, speeds = [], []
        for k in range(1, len(self.frames) - 1):
            fd = (self.frames[k + 1][0] - self.frames[k - 1][0]) / (2 * dt)
            v = self.frames[k][1]
            errors.append(np.linalg.norm(fd - v, axis=1))
            speeds.append(np.linalg.norm(v, axis=1))
        rel = np.median(np.concatenate(errors)) / np.sqrt(np.mean(np.concatenate(speeds) ** 2))
        print("median |finite difference - velocity| / rms speed = %.3f" % rel)
        self.assertLess(rel, 0.15)
        self.assertGreater(np.concatenate(speeds).max(), 0.5)  # the dam did break

    def test_particles_stay_in_the_container(self):
        c = np.array(self.info["container"])
        r = self.info["particle_radius"]
        for x, _, _ in self.frames:
            self.assertTrue(np.all(x >= c[:3] + 0.5 * r) and np.all(x <= c[3:] - 0.5 * r))

    def test_pvd_reader_gives_the_same_frames(self):
        try:
            from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
        except ImportError:
            self.skipTest("ParaView's vtkPVDReader is not importable")
        reader = vtkPVDReader()
        reader.SetFileName(PVD)
        reader.UpdateInformation()
        steps = reader.GetOutputInformation(0).Get(
            reader.GetExecutive().TIME_STEPS())
        np.testing.assert_allclose(steps, self.series.times, atol=1e-9)
        for k in (0, 7, len(steps) - 1):
            reader.UpdateTimeStep(steps[k])
            x, v, ids = arrays(reader.GetOutputDataObject(0))
            np.testing.assert_array_equal(x, self.frames[k][0])
            np.testing.assert_array_equal(v, self.frames[k][1])


class AutomaticBoundsOnSeries(unittest.TestCase):
    def test_one_walk_then_one_read_per_step(self):
        series = particle_series.ParticleSeries(PVD, keep=False)
        executions = [0]
        series.AddObserver(vtkCommand.EndEvent,
                           lambda *a: executions.__setitem__(0, executions[0] + 1))
        r = 0.01
        field = vtkMetaballField()
        field.SetInputConnection(series.GetOutputPort())
        field.SetDefaultRadius(3 * r)
        field.SetThreshold(0.4)
        field.SetSampleSpacing(r)
        n = len(series.times)
        field.UpdateTimeStep(series.times[0])
        self.assertEqual(executions[0], n)  # the walk, ending at the first frame
        grid = None
        for k in range(1, n):
            field.UpdateTimeStep(series.times[k])
            image = field.GetOutput()
            g = (image.GetOrigin(), image.GetDimensions(), image.GetSpacing())
            self.assertTrue(grid is None or g == grid)
            grid = g
        self.assertEqual(executions[0], 2 * n - 1)  # one read per step after the walk
        field.SetThreshold(0.3)  # a parameter of the field alone: no new walk
        field.UpdateTimeStep(series.times[3])
        self.assertEqual(executions[0], 2 * n)

        b = np.array(field.GetOutput().GetBounds())
        margin = 4 * r
        for k in range(n):
            x = arrays(series.frame(k))[0]
            np.testing.assert_array_less(b[0::2] + margin + 3 * r - 1e-9, x.min(0))
            np.testing.assert_array_less(x.max(0), b[1::2] - margin - 3 * r + 1e-9)


if __name__ == "__main__":
    unittest.main(verbosity=2)
