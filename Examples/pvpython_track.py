"""Track a paper scene with the SurfaceTracking ParaView plugin, from pvpython or pvbatch.

    pvpython Examples/pvpython_track.py [--plugin PATH] [--scene Rotation] [--output DIR] ...

Pipeline: Paper Scene Source -> Metaball Field -> Surface Tracker. The field's grid spans every
particle's support at every frame and its threshold is the scene's suggested one. The script
steps through some of the scene's times, saves a screenshot at each (mesh coloured by
Determinacy), writes the whole tracked series as a .pvd (one .vtp per time step), and prints
where it put them.

The plugin is taken from --plugin, else from the environment variable SURFACETRACKING_PLUGIN,
else from the build tree next to this script (build/lib/paraview-5.11/plugins/SurfaceTracking/);
each may name SurfaceTracking.so or the folder holding it.

The functions (load_plugin, field_bounds, build_pipeline) are also used by the plugin tests.
"""
import argparse
import os

from paraview import servermanager
from paraview import simple

PLUGIN_FILE = "SurfaceTracking.so"
DEFAULT_PLUGIN_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "build",
                                  "lib", "paraview-5.11", "plugins", "SurfaceTracking")
PROXIES = ("PaperSceneSource", "MetaballField", "SurfaceTracker")
SCENES = ["Translation", "Rotation", "Orbit", "Fused rotation", "Screw"]


def plugin_path(path=None):
    """The plugin library: `path`, else $SURFACETRACKING_PLUGIN, else the build tree's; a folder
    stands for the SurfaceTracking.so in it."""
    path = path or os.environ.get("SURFACETRACKING_PLUGIN") or DEFAULT_PLUGIN_DIR
    if os.path.isdir(path):
        path = os.path.join(path, PLUGIN_FILE)
    path = os.path.normpath(os.path.abspath(path))
    if not os.path.isfile(path):
        raise FileNotFoundError("SurfaceTracking plugin not found at %s (build it, or pass "
                                "--plugin / set SURFACETRACKING_PLUGIN)" % path)
    return path


def plugin_loaded():
    """Whether the session knows the plugin's proxies (e.g. auto-loaded from PV_PLUGIN_PATH)."""
    definitions = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
    return bool(definitions.HasDefinition("filters", "SurfaceTracker"))


def load_plugin(path=None, ns=None):
    """Loads the plugin in this session, unless it is loaded already (then `path` is not used),
    on the client side: in pvpython and pvbatch that is where the pipeline runs. Defines the
    constructors PaperSceneSource, MetaballField and SurfaceTracker in paraview.simple, and in
    `ns` (e.g. globals()) if given. Returns the path loaded, or None if it was loaded already."""
    loaded = None
    if not plugin_loaded():
        loaded = plugin_path(path)
        simple.LoadPlugin(loaded, remote=False)
    if ns is not None:
        ns.update({name: getattr(simple, name) for name in PROXIES})
    return loaded


def field_bounds(scene):
    """A ModelBounds for Metaball Field: the box holding every particle's support (centre
    +- the largest radius) at every time step of `scene`, padded by 0.1 BallRadius, as
    vtkPaperSceneSource::GetSuggestedBounds() does for the continuous motion."""
    frames = simple.GroupTimeSteps(Input=scene)
    frames.UpdatePipeline()
    centres = frames.GetDataInformation().GetBounds()
    radius = frames.PointData["Radius"].GetRange()[1]
    simple.Delete(frames)
    pad = radius + 0.1 * scene.BallRadius
    return [c - pad if k % 2 == 0 else c + pad for k, c in enumerate(centres)]


def build_pipeline(scene="Rotation", grid=48, frames=60, revolutions=1.0, **tracker_properties):
    """Paper Scene Source -> Metaball Field (grid^3 points over field_bounds, the scene's suggested
    threshold) -> Surface Tracker (tracker_properties by name, e.g. FairingIterations=5).
    Returns (scene, field, tracker)."""
    source = simple.PaperSceneSource(Scene=scene, FramesPerRevolution=frames,
                                     Revolutions=revolutions)
    source.UpdatePipelineInformation()  # SuggestedThreshold, TimestepValues
    field = simple.MetaballField(Input=source, ModelBounds=field_bounds(source),
                                 SampleDimensions=[grid, grid, grid],
                                 Threshold=source.SuggestedThreshold)
    # The tracker's array list is filled from the field's data: update the field first.
    field.UpdatePipeline(source.TimestepValues[0])
    tracker = simple.SurfaceTracker(Input=field, SelectInputScalars=["POINTS", "Metaball"],
                                    **tracker_properties)
    tracker.UpdatePipelineInformation()
    return source, field, tracker


def show_tracked(tracker, view, color_range=(0.0, 1.0)):
    """Shows the tracked mesh in `view` coloured by Determinacy over color_range (sigma_min /
    sigma_max of the velocity system; band flow, the default: of its neighbourhoods' translation
    fits, low where the band shows one direction only; rigid completion: about 0.04 on a ball,
    whose turning is invisible in f, so color_range (0, 0.1) suits it)."""
    display = simple.Show(tracker, view)
    simple.ColorBy(display, ("POINTS", "Determinacy"))
    lut = simple.GetColorTransferFunction("Determinacy")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(*color_range)
    lut.AutomaticRescaleRangeMode = "Never"
    return display


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plugin", help="SurfaceTracking.so or its folder")
    parser.add_argument("--scene", default="Rotation", choices=SCENES)
    parser.add_argument("--grid", type=int, default=48, help="grid points per axis (48)")
    parser.add_argument("--frames", type=int, default=60, help="frames per revolution (60)")
    parser.add_argument("--revolutions", type=float, default=0.5, help="time range (0.5)")
    parser.add_argument("--velocity-method", default="Band flow",
                        help="Normal, Total velocity, Curvature invariance, Rigid completion or "
                        "Band flow (the default)")
    parser.add_argument("--fairing-iterations", type=int, default=10)
    parser.add_argument("--screenshots", type=int, default=4,
                        help="number of screenshots, evenly spread over the times (4)")
    parser.add_argument("--size", type=int, nargs=2, default=[800, 600], metavar=("W", "H"))
    parser.add_argument("--output", default="pvpython_track_output", help="output folder")
    args = parser.parse_args(argv)

    print("plugin:", load_plugin(args.plugin) or "loaded already (PV_PLUGIN_PATH)")
    scene, field, tracker = build_pipeline(
        args.scene, args.grid, args.frames, args.revolutions,
        VelocityMethod=args.velocity_method, FairingIterations=args.fairing_iterations)
    times = list(tracker.TimestepValues)
    os.makedirs(args.output, exist_ok=True)

    view = simple.CreateRenderView()
    view.ViewSize = args.size
    view.OrientationAxesVisibility = 0
    show_tracked(tracker, view)
    simple.Show(simple.Outline(Input=field), view)
    # Obliquely from above (the scenes turn about z), then fitted to the field's box.
    view.CameraPosition = [4.2, -5.5, 4.5]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    animation = simple.GetAnimationScene()
    animation.UpdateAnimationUsingDataTimeSteps()
    count = max(1, min(args.screenshots, len(times)))
    picks = sorted({round(k * (len(times) - 1) / max(1, count - 1)) for k in range(count)})
    for index in picks:
        t = times[index]
        animation.AnimationTime = t  # the view shows the tracker at t
        tracker.UpdatePipeline(t)
        mesh = servermanager.Fetch(tracker)
        status = mesh.GetPointData().GetArray("Status")
        inside = sum(1 for i in range(status.GetNumberOfTuples()) if status.GetValue(i) != 1)
        png = os.path.join(args.output, "tracked_%04d.png" % index)
        simple.SaveScreenshot(png, view, ImageResolution=args.size)
        print("t = %.4f (tracked to %.4f): %d vertices, %d inside the grid -> %s"
              % (t, mesh.GetFieldData().GetArray("TrackedTime").GetValue(0),
                 mesh.GetNumberOfPoints(), inside, png))

    # The whole series, one .vtp per time step; the tracker continues from frame to frame.
    pvd = os.path.join(args.output, "tracked.pvd")
    simple.SaveData(pvd, proxy=tracker, WriteTimeSteps=1)
    print("tracked series (%d time steps) -> %s" % (len(times), pvd))


if __name__ == "__main__":
    # No sys.exit() after rendering: in ParaView 5.11's pvpython under X that ends in a
    # GLXBadContext error (exit status 1) while the interpreter is torn down.
    main()
