"""A non-rigid scene with an exactly known material motion: the paper's three metaballs seen
through a time-varying affine map A(t).

The reference field is the ROTATION scene's at t = 0, g(X) = sum w (1 - |X - c_i|^2/s^2)^3 - T
(paper Eq. 13). The frame at time t is f(x, t) = g(A(t)^-1 x): every material point X of the
reference blob sits at x = A(t) X, so a vertex that starts at x0 (A(0) = I) belongs at
A(t) x0. That is the exact motion the errors are measured against. It is exact by construction,
not by a fit: f is constant along x(t) = A(t) x0, and the tangential part of the motion is the
one the map defines (as for the rigid scenes, any motion along the surface is consistent with f;
the scene's map is the reference).

A(t) = [[1 + a sin 2 pi t,  b sin 4 pi t,  0],
        [0,                 1,             0],
        [0,                 0,             1 - c sin 2 pi t]]

stretches and compresses the cluster along x (the two lower balls move apart, then are pushed
together, more fused than at the start), shears it at twice that frequency (the upper ball slides
sideways at its own speed), and squeezes it along z: the balls move apart and back together at
different speeds, and each one deforms into an ellipsoid. The map is a diffeomorphism, so the
topology never changes (the tracker keeps the initial mesh's connectivity; a scene that splits
would have no exact vertex positions).
"""
import numpy as np
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy


class WarpedBalls:
    """The scene: balls (centres, radii, weights), threshold, map coefficients (a, b, c),
    frames per period and periods. Mimics the parts of vtkPaperSceneSource the experiments use
    (GetNumberOfTimeSteps, GetSuggestedBounds, GetSuggestedThreshold, TransformPoints)."""

    def __init__(self, centres, radii, weights, threshold, stretch, shear, squeeze,
                 frames_per_period, periods):
        self.centres = np.asarray(centres, dtype=np.float64)
        self.radii = np.asarray(radii, dtype=np.float64)
        self.weights = np.asarray(weights, dtype=np.float64)
        self.threshold = float(threshold)
        self.coef = (float(stretch), float(shear), float(squeeze))
        self.frames = int(frames_per_period)
        self.periods = float(periods)

    def A(self, t):
        a, b, c = self.coef
        s = np.sin(2.0 * np.pi * t)
        return np.array([[1.0 + a * s, b * np.sin(4.0 * np.pi * t), 0.0],
                         [0.0, 1.0, 0.0],
                         [0.0, 0.0, 1.0 - c * s]])

    def GetNumberOfTimeSteps(self):
        return int(round(self.periods * self.frames)) + 1

    def times(self):
        return np.arange(self.GetNumberOfTimeSteps()) / float(self.frames)

    def GetSuggestedThreshold(self):
        return self.threshold

    def GetSuggestedBounds(self, bounds):
        """The box that holds every ball's support at every frame, plus 0.1 (as the paper
        scenes)."""
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        corners = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)],
                           dtype=np.float64)
        t_end = (self.GetNumberOfTimeSteps() - 1) / float(self.frames)
        for t in np.linspace(0.0, t_end, int(np.ceil(400 * max(t_end, 0.01))) + 1):
            At = self.A(t)
            for c, r in zip(self.centres, self.radii):
                x = (c + r * corners) @ At.T  # the image of the ball's box contains its support
                lo, hi = np.minimum(lo, x.min(0)), np.maximum(hi, x.max(0))
        for a in range(3):
            bounds[2 * a], bounds[2 * a + 1] = lo[a] - 0.1, hi[a] + 0.1

    def field(self, x, y, z, t):
        X = np.stack([x, y, z], axis=-1) @ np.linalg.inv(self.A(t)).T
        f = np.full(x.shape, -self.threshold)
        for c, r, w in zip(self.centres, self.radii, self.weights):
            r2 = ((X - c) ** 2).sum(-1) / (r * r)
            f += np.where(r2 < 1.0, w * (1.0 - np.minimum(r2, 1.0)) ** 3, 0.0)
        return f

    def exact(self, t, p0):
        """Exact positions at time t of points p0 (n x 3) given at t = 0."""
        return p0 @ (self.A(t) @ np.linalg.inv(self.A(0.0))).T

    def TransformPoints(self, t, points_in, points_out):
        p = self.exact(t, vtk_to_numpy(points_in.GetData()).astype(np.float64))
        points_out.SetData(numpy_to_vtk(np.ascontiguousarray(p), deep=1))


class WarpedField(VTKPythonAlgorithmBase):
    """The scene's frames as a temporal vtkImageData source (point scalars 'f', double), on
    SetModelBounds / SetSampleDimensions like vtkMetaballField."""

    def __init__(self, scene):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType='vtkImageData')
        self.scene = scene
        self.bounds = [-1.0, 1.0] * 3
        self.dims = [32, 32, 32]

    def SetModelBounds(self, bounds):
        self.bounds = list(bounds)
        self.Modified()

    def SetSampleDimensions(self, dims):
        self.dims = list(dims)
        self.Modified()

    def SetThreshold(self, threshold):
        self.scene.threshold = float(threshold)
        self.Modified()

    def _geometry(self):
        origin = [self.bounds[2 * a] for a in range(3)]
        spacing = [(self.bounds[2 * a + 1] - self.bounds[2 * a]) / (self.dims[a] - 1)
                   for a in range(3)]
        return origin, spacing

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        origin, spacing = self._geometry()
        d = self.dims
        info.Set(SDDP.WHOLE_EXTENT(), 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1)
        info.Set(vtkImageData.SPACING(), *spacing)
        info.Set(vtkImageData.ORIGIN(), *origin)
        times = list(self.scene.times())
        info.Set(SDDP.TIME_STEPS(), times, len(times))
        info.Set(SDDP.TIME_RANGE(), [times[0], times[-1]], 2)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        t = info.Get(SDDP.UPDATE_TIME_STEP()) if info.Has(SDDP.UPDATE_TIME_STEP()) else 0.0
        origin, spacing = self._geometry()
        img = vtkImageData.GetData(outInfo)
        img.SetDimensions(*self.dims)
        img.SetOrigin(*origin)
        img.SetSpacing(*spacing)
        z, y, x = np.meshgrid(*[origin[a] + spacing[a] * np.arange(self.dims[a])
                                for a in (2, 1, 0)], indexing='ij')
        arr = numpy_to_vtk(np.ascontiguousarray(self.scene.field(x, y, z, t).ravel()), deep=1)
        arr.SetName('f')
        img.GetPointData().SetScalars(arr)
        return 1
