"""No vertex lost: at the grid's boundary, and in the flat region of a field of compact support.

Walls. Surfaces cut by the grid's boundary (a fluid against its container, a volume cropped
through an object): the tracker keeps every vertex, moves the mesh's boundary within the face it
lies on, and follows the motion. The field is a blob of metaballs whose centres lie on the grid's
low x face (x = 0), so the grid cuts it in half and the Flying Edges contour is open, with its
boundary on that face. Before the wall handling, these vertices stopped at once: a Newton step
left the box by a hair (OUTSIDE_GRID).

Flat region. Beyond a metaball's support f = -T exactly, with zero gradient: a vertex there has no
direction to the surface, and Newton cannot start. The tracker searches along the vertex's mesh
normal: a mesh with vertices pushed out into the flat region comes back onto the surface, and
tracks.
"""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tracking_test_utils import FunctionImageSource  # noqa: E402

from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

from surfacetracking import vtkSurfaceTracker  # noqa: E402

THRESHOLD = 0.3
RADIUS = 1.0
H = 0.08  # grid spacing
FRAMES = 24


def blob(centres):
    """f(x, y, z, t) of metaballs (paper Eq. 13) at centres(t) (a list of 3-vectors)."""
    def f(x, y, z, t):
        value = np.full(x.shape, -THRESHOLD)
        for c in centres(t):
            r2 = ((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) / RADIUS ** 2
            value += np.where(r2 < 1.0, (1.0 - np.minimum(r2, 1.0)) ** 3, 0.0)
        return value
    return f


def translating(t):
    """One ball sliding along the wall: 0.25 radius per unit time along y."""
    return [np.array([0.0, 0.25 * t, 0.0])]


ANGULAR_SPEED = 0.5 * math.pi  # radians per unit time: a quarter turn per unit time


def rotating(t):
    """Two fused balls on the wall, turning about the wall's normal (the x axis)."""
    a = ANGULAR_SPEED * t
    d = np.array([0.0, math.cos(a), math.sin(a)]) * 0.35
    return [d, -d]


def rotation_x(angle, p):
    c, s = math.cos(angle), math.sin(angle)
    q = p.copy()
    q[:, 1] = c * p[:, 1] - s * p[:, 2]
    q[:, 2] = s * p[:, 1] + c * p[:, 2]
    return q


def source(centres, t_end, x_min=0.0):
    """The frames on a grid from x_min (the wall at 0 by default) to 1.3, y and z in [-1.5, 1.5]
    (wide enough for the support throughout)."""
    n = int(round(1.5 / H)) + 1
    times = list(np.linspace(0.0, t_end, FRAMES + 1))
    return FunctionImageSource(blob(centres), times,
                               dims=(int(round((1.3 - x_min) / H)) + 1, 2 * n - 1, 2 * n - 1),
                               origin=(x_min, -1.5, -1.5), spacing=(H, H, H))


class WallTest(unittest.TestCase):
    def track(self, centres, t_end, method, x_min=0.0):
        src = source(centres, t_end, x_min)
        tracker = vtkSurfaceTracker()
        tracker.SetInputConnection(src.GetOutputPort())
        tracker.SetVelocityMethod(method)
        frames = []
        for t in src.time_values:
            tracker.UpdateTimeStep(t)
            out = tracker.GetOutput()
            frames.append((t, vtk_to_numpy(out.GetPoints().GetData()).copy(),
                           vtk_to_numpy(out.GetPointData().GetArray('Status')).copy()))
        self.src = src  # keep the source alive with the tracker
        return frames

    def check_walls(self, frames):
        _, p0, _ = frames[0]
        on_wall = np.abs(p0[:, 0]) < 1e-9
        # The contour's boundary lies on the wall: a good part of the mesh starts there.
        self.assertGreater(on_wall.sum(), 20)
        for t, p, status in frames:
            stopped = np.isin(status, (1, 2))
            self.assertEqual(int(stopped.sum()), 0, 'vertices stopped at t = %g' % t)
            # None leaves the grid, and the boundary stays on its face.
            self.assertGreaterEqual(p[:, 0].min(), 0.0)
            np.testing.assert_array_equal(p[on_wall, 0], 0.0)
        return on_wall

    def test_translation_along_the_wall(self):
        for method in (vtkSurfaceTracker.NORMAL_VELOCITY, vtkSurfaceTracker.RIGID_COMPLETION):
            with self.subTest(method=vtkSurfaceTracker.GetVelocityMethodName(method)):
                frames = self.track(translating, 1.0, method)
                on_wall = self.check_walls(frames)
                t, p, _ = frames[-1]
                p0 = frames[0][1]
                # Every vertex stays on the surface of the moved ball (the cut sphere of radius
                # r0 where (1 - r0^2)^3 = T).
                r0 = RADIUS * math.sqrt(1.0 - THRESHOLD ** (1.0 / 3.0))
                dist = np.linalg.norm(p - translating(t)[0], axis=1)
                self.assertLess(np.abs(dist - r0).max(), 0.02 * r0)
                if method == vtkSurfaceTracker.RIGID_COMPLETION:
                    # The motion is followed, tangential part included, on the wall too.
                    exact = p0 + translating(t)[0] - translating(0.0)[0]
                    err = np.linalg.norm(p - exact, axis=1)
                    self.assertLess(err.mean(), 0.01 * RADIUS)
                    self.assertLess(err[on_wall].max(), 0.05 * RADIUS)

    def test_rotation_about_the_wall_normal(self):
        def error(frames):
            t, p, _ = frames[-1]
            return np.linalg.norm(p - rotation_x(ANGULAR_SPEED * t, frames[0][1]), axis=1)
        frames = self.track(rotating, 0.5, vtkSurfaceTracker.RIGID_COMPLETION)
        on_wall = self.check_walls(frames)
        err = error(frames)
        # The same blob on a grid that holds all of it: the cut one, which sees half the blob,
        # is followed as well (an eighth of a turn; about 5 % of the radius for both on this
        # coarse grid), and its boundary on the wall better than the rest.
        whole = error(self.track(rotating, 0.5, vtkSurfaceTracker.RIGID_COMPLETION, x_min=-1.3))
        self.assertLess(err.mean(), 1.1 * whole.mean())
        self.assertLess(err.mean(), 0.06 * RADIUS)
        self.assertLess(err[on_wall].mean(), err.mean())


class FlatRegionTest(unittest.TestCase):
    def test_vertices_pushed_into_the_flat_region_come_back(self):
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
        n = int(round(1.5 / H)) + 1
        times = list(np.linspace(0.0, 1.0, FRAMES + 1))
        src = FunctionImageSource(blob(translating), times, dims=(2 * n - 1,) * 3,
                                  origin=(-1.5, -1.5, -1.5), spacing=(H, H, H))
        src.UpdateTimeStep(0.0)
        contour = vtkFlyingEdges3D()
        contour.SetInputData(src.GetOutputDataObject(0))
        contour.SetValue(0, 0.0)
        contour.Update()
        mesh = vtkPolyData()
        mesh.DeepCopy(contour.GetOutput())
        p = vtk_to_numpy(mesh.GetPoints().GetData())
        # One vertex in five pushed out radially to r = 1.2, beyond the support (r = 1): f = -T,
        # zero gradient, 0.63 from the surface (8 cells).
        r0 = RADIUS * math.sqrt(1.0 - THRESHOLD ** (1.0 / 3.0))
        pushed = np.arange(len(p)) % 5 == 0
        p[pushed] *= (1.2 / np.linalg.norm(p[pushed], axis=1))[:, None]
        mesh.GetPoints().Modified()
        tracker = vtkSurfaceTracker()
        tracker.SetInputConnection(src.GetOutputPort())
        tracker.SetSurfaceData(mesh)
        for t in times:
            tracker.UpdateTimeStep(t)
            out = tracker.GetOutput()
            x = vtk_to_numpy(out.GetPoints().GetData())
            status = vtk_to_numpy(out.GetPointData().GetArray('Status'))
            self.assertEqual(int(np.isin(status, (1, 2)).sum()), 0, 'stopped at t = %g' % t)
            dist = np.linalg.norm(x - translating(t)[0], axis=1)
            self.assertLess(np.abs(dist - r0).max(), 0.02 * r0, 't = %g' % t)


if __name__ == '__main__':
    unittest.main(verbosity=2)
