"""Shared helpers for the Python tests: paper-scene pipelines, a temporal image source driven by
a Python function, error capture, and errors against the exact rigid motion."""
import os
import sys

import numpy as np
from vtkmodules.vtkCommonCore import vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.util.vtkConstants import VTK_STRING

from surfacetracking import vtkMetaballField, vtkPaperSceneSource, vtkSurfaceTracker

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..',
                                'Examples', 'experiments'))
from runner import mesh_changed  # noqa: E402


class ScenePipeline:
    """vtkPaperSceneSource -> vtkMetaballField -> vtkSurfaceTracker, references kept."""

    def __init__(self, scene=vtkPaperSceneSource.ROTATION, grid=48, frames=60, revolutions=1.0):
        self.scene = vtkPaperSceneSource()
        self.scene.SetScene(scene)
        self.scene.SetFramesPerRevolution(frames)
        self.scene.SetRevolutions(revolutions)
        self.field = vtkMetaballField()
        self.field.SetInputConnection(self.scene.GetOutputPort())
        bounds = [0.0] * 6
        self.scene.GetSuggestedBounds(bounds)
        self.field.SetModelBounds(bounds)
        self.field.SetSampleDimensions(grid, grid, grid)
        self.field.SetThreshold(self.scene.GetSuggestedThreshold())
        self.tracker = vtkSurfaceTracker()
        self.tracker.SetInputConnection(self.field.GetOutputPort())
        self.frames = frames
        self.spacing = (bounds[1] - bounds[0]) / (grid - 1)
        self.initial = None

    def times(self):
        n = self.scene.GetNumberOfTimeSteps()
        return [k / self.frames for k in range(n)]

    def track(self, t):
        """Output points (copy) at time t."""
        self.tracker.UpdateTimeStep(t)
        out = self.tracker.GetOutput()
        pts = vtk_to_numpy(out.GetPoints().GetData()).copy()
        if self.initial is None:
            self.initial = pts
        return pts

    def exact(self, t, initial=None):
        init = vtkPoints()
        init.SetDataTypeToDouble()
        init.SetData(numpy_to_vtk(np.ascontiguousarray(self.initial if initial is None else initial)))
        moved = vtkPoints()
        moved.SetDataTypeToDouble()
        self.scene.TransformPoints(t, init, moved)
        return vtk_to_numpy(moved.GetData())

    def errors_over_time(self, t_end):
        """Mean vertex error (length units) at each frame up to t_end, and the final points.
        Once the tracker changed the mesh (remeshing, topology change), each vertex's material
        start is its position less Displacement."""
        self.tracker.UpdateTimeStep(0.0)
        self.initial = None
        self.track(0.0)
        errors = []
        pts = self.initial
        for t in self.times()[1:]:
            if t > t_end + 1e-12:
                break
            pts = self.track(t)
            out = self.tracker.GetOutput()
            start = None
            if mesh_changed(out):
                start = pts - vtk_to_numpy(out.GetPointData().GetArray('Displacement'))
            errors.append(np.linalg.norm(pts - self.exact(t, start), axis=1).mean())
        return np.array(errors), pts



class FunctionImageSource(VTKPythonAlgorithmBase):
    """A temporal vtkImageData source: scalars 'f' = func(x, y, z, t) (numpy arrays), with
    per-time-step overrides of the grid via geometry(t) -> (dims, origin, spacing)."""

    def __init__(self, func, times, dims=(32, 32, 32), origin=(-1, -1, -1), spacing=None,
                 geometry=None, dtype=np.float64):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType='vtkImageData')
        self.func = func
        self.time_values = list(times)
        self.dims = dims
        self.origin = origin
        self.spacing = spacing or tuple(2.0 / (d - 1) for d in dims)
        self.geometry = geometry
        self.dtype = dtype

    def _geometry(self, t):
        if self.geometry is not None:
            return self.geometry(t)
        return self.dims, self.origin, self.spacing

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        dims, origin, spacing = self._geometry(self.time_values[0] if self.time_values else 0.0)
        info.Set(SDDP.WHOLE_EXTENT(), 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
        info.Set(vtkImageData.SPACING(), *spacing)
        info.Set(vtkImageData.ORIGIN(), *origin)
        if self.time_values:
            info.Set(SDDP.TIME_STEPS(), self.time_values, len(self.time_values))
            info.Set(SDDP.TIME_RANGE(), [self.time_values[0], self.time_values[-1]], 2)
        else:
            info.Remove(SDDP.TIME_STEPS())
            info.Remove(SDDP.TIME_RANGE())
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        t = info.Get(SDDP.UPDATE_TIME_STEP()) if info.Has(SDDP.UPDATE_TIME_STEP()) else 0.0
        dims, origin, spacing = self._geometry(t)
        img = vtkImageData.GetData(outInfo)
        img.SetDimensions(*dims)
        img.SetOrigin(*origin)
        img.SetSpacing(*spacing)
        z, y, x = np.meshgrid(*[origin[a] + spacing[a] * np.arange(dims[a]) for a in (2, 1, 0)],
                              indexing='ij')
        values = np.asarray(self.func(x, y, z, t), dtype=self.dtype).ravel()
        arr = numpy_to_vtk(values, deep=1)
        arr.SetName('f')
        img.GetPointData().SetScalars(arr)
        return 1


def metaball(cx, cy, cz, radius=1.0, threshold=0.3):
    """A Python function of (x, y, z, t) for one metaball whose centre is (cx(t), cy(t), cz(t))."""
    def f(x, y, z, t):
        r2 = ((x - cx(t)) ** 2 + (y - cy(t)) ** 2 + (z - cz(t)) ** 2) / radius ** 2
        return np.where(r2 < 1.0, (1.0 - r2) ** 3, 0.0) - threshold
    return f


class Messages:
    """Collects the error and warning events of a VTK object (and keeps them off stderr)."""

    def __init__(self, obj):
        self.errors, self.warnings = [], []
        obj.AddObserver(vtkCommand.ErrorEvent, self._error)
        obj.AddObserver(vtkCommand.WarningEvent, self._warning)

    @calldata_type(VTK_STRING)
    def _error(self, obj, event, data=None):
        self.errors.append(str(data))

    @calldata_type(VTK_STRING)
    def _warning(self, obj, event, data=None):
        self.warnings.append(str(data))

    def clear(self):
        self.errors, self.warnings = [], []
