"""pvbatch: the SurfaceTracking plugin's proxies track the Translation scene.

Loads the plugin with LoadPlugin(path, remote=False, ns=globals()) (path from the environment
variable SURFACETRACKING_PLUGIN), builds Paper Scene Source -> Metaball Field -> Surface Tracker
(grid 32, 24 frames per revolution, a quarter revolution), sets properties by name, fetches the
output at every time step with servermanager.Fetch and checks:
  - the tracker's TimestepValues are the scene's (k / 24, k = 0..6);
  - the output point arrays (names, components, finite values, Determinacy in [0, 1], Status
    TRACKED) and the field data TrackedTime = the requested time;
  - the mesh moves with the ball: the mean Displacement is (speed t, 0, 0) within 5% of speed t
    (at t = 0: within 1e-4, the projection of the initial contour);
  - LengthScale is the sphere's radius of curvature within 5%;
  - Reinitialize restarts the tracking and gives the same mesh again;
  - VelocityMethod "Rigid completion" (3) moves the mesh with the ball too;
  - an initial mesh on the Surface input (a Sphere source near the surface) is tracked, keeping
    its points and carrying its Normals array along.
"""
import math
import os
import sys

from paraview import servermanager
from paraview.simple import *
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

from pvpython_track import field_bounds

FAILURES = []


def check(ok, message):
    print(("ok      " if ok else "FAILED  ") + message)
    if not ok:
        FAILURES.append(message)


def fetch(proxy, t):
    proxy.UpdatePipeline(t)
    return servermanager.Fetch(proxy)


LoadPlugin(os.environ["SURFACETRACKING_PLUGIN"], remote=False, ns=globals())

SPEED = 0.5
FRAMES = 24
scene = PaperSceneSource(Scene="Translation", TranslationSpeed=SPEED, FramesPerRevolution=FRAMES,
                         Revolutions=0.25)
scene.UpdatePipelineInformation()
scene_times = list(scene.TimestepValues)
check(np.allclose(scene_times, [k / FRAMES for k in range(7)]), "scene TimestepValues k/24")
check(abs(scene.SuggestedThreshold - 0.3) < 1e-12, "scene SuggestedThreshold 0.3")

field = MetaballField(Input=scene, ModelBounds=field_bounds(scene), SampleDimensions=[32] * 3,
                      Threshold=scene.SuggestedThreshold)
field.UpdatePipeline(scene_times[0])

tracker = SurfaceTracker(Input=field)
check(list(tracker.SelectInputScalars) == ["POINTS", "Metaball"],
      "SelectInputScalars defaults to the field's array: %s" % list(tracker.SelectInputScalars))
check(tracker.SMProxy.GetProperty("VelocityMethod").GetElement(0) == 4,
      "VelocityMethod defaults to Band flow (4)")
tracker.VelocityMethod = "Curvature invariance"
tracker.FairingIterations = 5
check(tracker.GetProperty("VelocityMethod").GetData() == "Curvature invariance"
      and tracker.SMProxy.GetProperty("VelocityMethod").GetElement(0) == 2,
      "VelocityMethod by name = 2")
check(tracker.FairingIterations == 5 and tracker.FairingStiffness == 0.5
      and tracker.IsoValue == 0.0 and tracker.CurvatureFormula == "Kanatani",
      "properties by name, defaults")
tracker.UpdatePipelineInformation()
check(list(tracker.TimestepValues) == scene_times, "tracker TimestepValues = the scene's")

ARRAYS = {"Velocity": 3, "NormalSpeed": 1, "Residual": 1, "Determinacy": 1,
          "SurfaceDistance": 1, "FairingDisplacement": 1, "Displacement": 3, "Status": 1}
first = None
for t in scene_times:
    mesh = fetch(tracker, t)
    pd = mesh.GetPointData()
    if first is None:
        first = mesh.GetNumberOfPoints()
        check(first > 500 and mesh.GetNumberOfPolys() > 1000,
              "initial contour: %d points, %d triangles" % (first, mesh.GetNumberOfPolys()))
    tracked_time = mesh.GetFieldData().GetArray("TrackedTime").GetValue(0)
    check(abs(tracked_time - t) < 1e-12 and mesh.GetNumberOfPoints() == first,
          "t = %.4f: fetched the mesh tracked to %.4f, %d points" % (t, tracked_time, first))
    for name, components in ARRAYS.items():
        array = pd.GetArray(name)
        values = vtk_to_numpy(array) if array else None
        check(array is not None and array.GetNumberOfComponents() == components
              and array.GetNumberOfTuples() == first and np.all(np.isfinite(values)),
              "  %s: %s components, finite" % (name, components))
    determinacy = vtk_to_numpy(pd.GetArray("Determinacy"))
    status = vtk_to_numpy(pd.GetArray("Status"))
    check(determinacy.min() >= 0.0 and determinacy.max() <= 1.0, "  Determinacy in [0, 1]")
    check(np.all(status == 0), "  Status TRACKED everywhere: %s" % np.bincount(status).tolist())
    mean = vtk_to_numpy(pd.GetArray("Displacement")).mean(axis=0)
    expected = SPEED * t
    # At t = 0 only the projection of the contour onto the surface moves the points.
    tolerance = 0.05 * expected if t > 0 else 1e-4
    check(np.linalg.norm(mean - [expected, 0.0, 0.0]) <= tolerance,
          "  mean Displacement %s = (speed t = %.4f, 0, 0) within %.1e"
          % (mean.round(5), expected, tolerance))

# The ball's surface is the sphere (1 - r^2)^3 = 0.3 about the ball's centre, r in BallRadius.
radius = math.sqrt(1.0 - 0.3 ** (1.0 / 3.0))
tracker.UpdatePropertyInformation()
check(abs(tracker.LengthScale - radius) <= 0.05 * radius,
      "LengthScale %.4f = the sphere's radius of curvature %.4f" % (tracker.LengthScale, radius))

last = vtk_to_numpy(fetch(tracker, scene_times[-1]).GetPoints().GetData()).copy()
tracker.SMProxy.InvokeCommand("Reinitialize")
again = vtk_to_numpy(fetch(tracker, scene_times[-1]).GetPoints().GetData())
check(np.allclose(last, again, rtol=0, atol=1e-12), "Reinitialize: tracked again, same mesh")

# Positional input: with Input= (a keyword), paraview.simple first gives the new proxy the
# active source (here the first tracker) as input, and SelectInputScalars defaults from its arrays.
rigid = SurfaceTracker(field, VelocityMethod="Rigid completion", FairingIterations=5)
check(list(rigid.SelectInputScalars) == ["POINTS", "Metaball"], "positional input: Metaball")
mean = vtk_to_numpy(fetch(rigid, scene_times[-1]).GetPointData().GetArray("Displacement"))
mean = mean.mean(axis=0)
expected = SPEED * scene_times[-1]
check(rigid.SMProxy.GetProperty("VelocityMethod").GetElement(0) == 3
      and np.linalg.norm(mean - [expected, 0.0, 0.0]) <= 0.05 * expected,
      "Rigid completion (3): mean Displacement %s = (%.4f, 0, 0) within 5%%"
      % (mean.round(5), expected))

# An initial mesh on the Surface input: a Sphere source a little inside the ball's surface.
sphere = Sphere(Center=[-0.5, 0.0, 0.0], Radius=0.95 * radius, ThetaResolution=24,
                PhiResolution=12)
sphere.UpdatePipeline()
surface_points = sphere.GetDataInformation().GetNumberOfPoints()
seeded = SurfaceTracker(Input=field, Surface=sphere, SelectInputScalars=["POINTS", "Metaball"],
                        FairingIterations=5)
mesh = fetch(seeded, scene_times[-1])
pd = mesh.GetPointData()
check(mesh.GetNumberOfPoints() == surface_points and pd.GetArray("Normals") is not None,
      "Surface input: %d points kept, Normals carried along" % mesh.GetNumberOfPoints())
distance = np.abs(vtk_to_numpy(pd.GetArray("SurfaceDistance")))
check(distance.max() < 1e-3, "Surface input: on the surface (|SurfaceDistance| <= %.1e)"
      % distance.max())
centre = vtk_to_numpy(mesh.GetPoints().GetData()).mean(axis=0)
expected = [-0.5 + SPEED * scene_times[-1], 0.0, 0.0]
check(np.linalg.norm(centre - expected) <= 0.05 * SPEED * scene_times[-1],
      "Surface input: centre %s moved to %s" % (centre.round(4), expected))

# The Remeshing group: off by default; on, the Sphere source's long thin triangles are remeshed
# (other point counts), Normals still carried, TrackedPointId added.
check(seeded.Remeshing == 0 and seeded.TopologyChange == 0 and seeded.TargetEdgeLength == 0,
      "Remeshing, TopologyChange off and TargetEdgeLength 0 (automatic) by default")
remeshed = SurfaceTracker(Input=field, Surface=sphere, SelectInputScalars=["POINTS", "Metaball"],
                          FairingIterations=5, Remeshing=1, TopologyChange=1)
mesh = fetch(remeshed, scene_times[-1])
pd = mesh.GetPointData()
ids = pd.GetArray("TrackedPointId")
check(mesh.GetNumberOfPoints() != surface_points and ids is not None
      and pd.GetArray("Normals") is not None
      and mesh.GetFieldData().GetArray("RemeshSplits") is not None,
      "Remeshing: %d points (the sphere source had %d), TrackedPointId, Normals, counts"
      % (mesh.GetNumberOfPoints(), surface_points))

if FAILURES:
    print("%d check(s) failed" % len(FAILURES))
    sys.exit(1)
print("all checks passed")
