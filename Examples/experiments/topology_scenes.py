"""Scenes whose topology changes, with a known material motion per ball: metaballs (paper
Eq. 13, f = sum w (1 - r^2/s^2)^3 - T) that move apart and together, so that their surface fuses
and splits.

- 'merge': two balls of radius s = 1 on the x axis at -a(t) and +a(t), a(t) = a_far - (a_far -
  a_near) sin^2(pi t): apart at t = 0 (a gap of 0.95 s between the two surfaces at T = 0.3),
  fused at t = 1/2 (a = 0.45, one peanut-shaped blob), apart again at t = 1. Two balls fuse at
  T = 0.3 when a < 0.685.
- 'pinch': the same blob from t = 1/2 (fused) to t = 1: a dumbbell whose neck thins and pinches.

Every material point moves with the ball on its side of the plane x = 0 at the start (x(t) =
x(0) + c_side(t) - c_side(0)); so a vertex's ball is its label, and after a fuse and part every
vertex should be back on its own ball.

The field source is warped.WarpedField (any scene with field(x, y, z, t) and times()):
field_source() puts it on a grid of cubic cells; contour() is the field's own surface.
"""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from runner import contour  # noqa: F401 (topology_scenes.contour: the field's own surface)


class MovingBalls:
    """Two balls on the x axis at -a(t), +a(t); t from t0 over `periods` unit times."""

    def __init__(self, a_far=1.05, a_near=0.45, radius=1.0, threshold=0.3, frames_per_period=120,
                 periods=1.0, t0=0.0):
        self.a_far, self.a_near, self.radius = float(a_far), float(a_near), float(radius)
        self.threshold = float(threshold)
        self.frames = int(frames_per_period)
        self.periods = float(periods)
        self.t0 = float(t0)

    def a(self, t):
        return self.a_far - (self.a_far - self.a_near) * np.sin(np.pi * t) ** 2

    def centres(self, t):
        a = self.a(t)
        return np.array([[-a, 0.0, 0.0], [a, 0.0, 0.0]])

    def GetNumberOfTimeSteps(self):
        return int(round(self.periods * self.frames)) + 1

    def times(self):
        return self.t0 + np.arange(self.GetNumberOfTimeSteps()) / float(self.frames)

    def GetSuggestedThreshold(self):
        return self.threshold

    def GetSuggestedBounds(self, bounds):
        """The balls' supports at their farthest, plus 0.1 (as the paper scenes)."""
        r = self.radius
        reach = self.a_far + r + 0.1
        for a, (lo, hi) in enumerate([(-reach, reach), (-r - 0.1, r + 0.1), (-r - 0.1, r + 0.1)]):
            bounds[2 * a], bounds[2 * a + 1] = lo, hi

    def field(self, x, y, z, t):
        f = np.full(x.shape, -self.threshold)
        for c in self.centres(t):
            r2 = ((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2) / self.radius ** 2
            f += np.where(r2 < 1.0, (1.0 - np.minimum(r2, 1.0)) ** 3, 0.0)
        return f

    def ball_of(self, p0):
        """0 for the left ball (x < 0 at t0), 1 for the right one."""
        return (np.asarray(p0)[:, 0] > 0.0).astype(int)

    def exact(self, t, p0):
        """Positions at time t of material points p0 (n x 3) given at t0: each with its ball."""
        p0 = np.asarray(p0, dtype=np.float64)
        shift = self.centres(t) - self.centres(self.t0)
        return p0 + shift[self.ball_of(p0)]

    def TransformPoints(self, t, points_in, points_out):
        p = self.exact(t, vtk_to_numpy(points_in.GetData()).astype(np.float64))
        points_out.SetData(numpy_to_vtk(np.ascontiguousarray(p), deep=1))


def make_scene(name, frames=120, periods=None):
    if name == 'merge':
        return MovingBalls(frames_per_period=frames, periods=1.0 if periods is None else periods)
    if name == 'pinch':
        return MovingBalls(frames_per_period=frames, periods=0.5 if periods is None else periods,
                           t0=0.5)
    raise ValueError(f"unknown topology scene '{name}' (merge, pinch)")


def field_source(scene, grid):
    """(warped.WarpedField of `scene` on cubic cells, `grid` points along the longest side of
    the scene's bounds; the cell size h)."""
    import warped
    src = warped.WarpedField(scene)
    b = [0.0] * 6
    scene.GetSuggestedBounds(b)
    lengths = [b[1] - b[0], b[3] - b[2], b[5] - b[4]]
    h = max(lengths) / (grid - 1)
    dims = [int(np.ceil(L / h - 1e-9)) + 1 for L in lengths]
    bounds = []
    for a in range(3):
        c, half = 0.5 * (b[2 * a] + b[2 * a + 1]), 0.5 * (dims[a] - 1) * h
        bounds += [c - half, c + half]
    src.SetModelBounds(bounds)
    src.SetSampleDimensions(dims)
    return src, h
