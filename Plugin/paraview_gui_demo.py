"""A ParaView GUI session with the plugin: `paraview --script=Plugin/paraview_gui_demo.py`.

Builds the example's pipeline (Examples/pvpython_track.py: Rotation scene, grid 48, 60 frames
per revolution, half a revolution), shows the tracked mesh coloured by Determinacy with the
field's outline, goes to t = 0.25 and selects the Surface Tracker so that its panel is shown.
Start paraview with PV_PLUGIN_PATH=<build>/lib/paraview-5.11/plugins/SurfaceTracking, or the
plugin is loaded from $SURFACETRACKING_PLUGIN or the build tree. Plugin/README.md tells how
Plugin/paraview-gui.png was taken with it.
"""
import os
import sys

from paraview import simple

# The GUI runs this file without __file__; SURFACETRACKING_SOURCE_DIR or the working directory
# (the repository) locates the example.
source_dir = os.environ.get("SURFACETRACKING_SOURCE_DIR", os.getcwd())
sys.path.insert(0, os.path.join(source_dir, "Examples"))
import pvpython_track  # noqa: E402

pvpython_track.load_plugin()
scene, field, tracker = pvpython_track.build_pipeline("Rotation", grid=48, frames=60,
                                                       revolutions=0.5)
view = simple.GetActiveViewOrCreate("RenderView")
display = pvpython_track.show_tracked(tracker, view)
display.SetScalarBarVisibility(view, True)
outline = simple.Outline(Input=field)
simple.Show(outline, view)
simple.Hide(scene, view)
simple.Hide(field, view)
animation = simple.GetAnimationScene()
animation.UpdateAnimationUsingDataTimeSteps()
animation.AnimationTime = 0.25
view.CameraPosition = [4.2, -5.5, 4.5]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
simple.SetActiveSource(tracker)
simple.Render(view)
