"""SurfaceTracking: track a triangle mesh through a time series of implicit fields.

    from surfacetracking import vtkSurfaceTracker, vtkMetaballField, vtkPaperSceneSource
"""
# The VTK modules our classes derive from must be loaded first (ParaView's VTK 9.2).
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401

from .SurfaceTrackingFilters import *  # noqa: F401,F403
