"""pvbatch: an image of the Rotation scene tracked by the plugin, against a baseline.

The plugin is auto-loaded from PV_PLUGIN_PATH (the test checks that it was). The pipeline is the
example's (Examples/pvpython_track.py: grid 32, 24 frames per revolution, a quarter revolution);
the mesh at t = 0.25 is shown coloured by Determinacy in a 400x300 render view with a fixed
camera, saved with SaveScreenshot to $SURFACETRACKING_TEST_OUTPUT/TestPluginRendering.png and
compared with Testing/Data/Baseline/TestPluginRendering.png by vtkTesting (threshold 0.15).
Without a baseline the test fails and leaves the image in $SURFACETRACKING_TEST_OUTPUT, to be
looked at and copied into the baseline folder.
"""
import os
import sys

from paraview import simple
from vtkmodules.vtkTestingRendering import vtkTesting

import pvpython_track

NAME = "TestPluginRendering"
SIZE = [400, 300]

if not pvpython_track.plugin_loaded():
    print("FAILED  the plugin was not auto-loaded from PV_PLUGIN_PATH=%s"
          % os.environ.get("PV_PLUGIN_PATH"))
    sys.exit(1)
pvpython_track.load_plugin()  # defines the constructors in paraview.simple

scene, field, tracker = pvpython_track.build_pipeline("Rotation", grid=32, frames=24,
                                                       revolutions=0.25, FairingIterations=5)
t_end = tracker.TimestepValues[-1]

view = simple.CreateRenderView()
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.32, 0.34, 0.43]
pvpython_track.show_tracked(tracker, view)
view.ViewTime = t_end
view.CameraPosition = [2.6, -3.4, 2.8]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0
simple.Render(view)

output = os.environ["SURFACETRACKING_TEST_OUTPUT"]
baseline = os.path.join(os.environ["SURFACETRACKING_BASELINE_DIR"], NAME + ".png")
os.makedirs(output, exist_ok=True)
image = os.path.join(output, NAME + ".png")
simple.SaveScreenshot(image, view, ImageResolution=SIZE)
print("image: %s" % image)

testing = vtkTesting()
for argument in ("-T", output, "-V", baseline):
    testing.AddArgument(argument)
if not os.path.isfile(baseline):
    print("FAILED  no baseline %s: look at %s and copy it there" % (baseline, image))
    sys.exit(1)
if testing.RegressionTest(image, 0.15) != vtkTesting.PASSED:
    print("FAILED  image differs from %s (see the .diff.png in %s)" % (baseline, output))
    sys.exit(1)
print("image matches %s" % baseline)
# Success ends without sys.exit(): after rendering, ParaView 5.11's teardown then fails.
