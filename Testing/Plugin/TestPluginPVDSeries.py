"""pvbatch: the tracker on a .pvd series read by ParaView's own PVD reader, as a GUI user meets it:
stepping forward one time step costs one frame read and one tracking step; stepping back starts
over from the start time."""
import os
import sys
import tempfile

from paraview.simple import LoadPlugin, PVDReader, servermanager
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

import surfacetracking  # noqa: F401  (the Python wrapping: GetCachedTimeIndex on the VTK object)
from surfacetracking import vtkMetaballField, vtkPaperSceneSource

LoadPlugin(os.environ['SURFACETRACKING_PLUGIN'], remote=False, ns=globals())
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print('FAIL:', what)


# A small series: 13 frames of the rotation scene, written inline (appended XML cannot be read
# back with VTK 9.2 and Debian 12's expat).
folder = tempfile.mkdtemp(prefix='surftrack-pvd-')
scene = vtkPaperSceneSource()
scene.SetFramesPerRevolution(48)
scene.SetRevolutions(0.25)
field = vtkMetaballField()
field.SetInputConnection(scene.GetOutputPort())
bounds = [0.0] * 6
scene.GetSuggestedBounds(bounds)
field.SetModelBounds(bounds)
field.SetSampleDimensions(32, 32, 32)
entries = []
for k in range(scene.GetNumberOfTimeSteps()):
    t = k / 48
    field.UpdateTimeStep(t)
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(field.GetOutput())
    writer.SetDataModeToBinary()
    writer.SetFileName(os.path.join(folder, 'frame_%03d.vti' % k))
    writer.Write()
    entries.append('    <DataSet timestep="%r" part="0" file="frame_%03d.vti"/>' % (t, k))
with open(os.path.join(folder, 'field.pvd'), 'w') as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
            '  <Collection>\n%s\n  </Collection>\n</VTKFile>\n' % '\n'.join(entries))

reader = PVDReader(FileName=os.path.join(folder, 'field.pvd'))
reader.UpdatePipeline()  # as the GUI's Apply: the array list then knows the reader's arrays
tracker = SurfaceTracker(Input=reader)
check(list(tracker.SelectInputScalars) == ['POINTS', 'Metaball'], 'default field array')
tracker.VelocityMethod = 'Rigid completion'
times = list(reader.TimestepValues)
check(list(tracker.TimestepValues) == times, 'TimestepValues follow the series')

reads = [0]
reader.GetClientSideObject().AddObserver(vtkCommand.EndEvent, lambda *a: reads.__setitem__(0, reads[0] + 1))
vtk_tracker = tracker.GetClientSideObject()

tracker.UpdatePipeline(times[0])
for k in range(1, len(times)):
    before = reads[0]
    tracker.UpdatePipeline(times[k])
    check(vtk_tracker.GetCachedTimeIndex() == k, 'cached index %d' % k)
    check(reads[0] - before == 1, 'step %d read %d frames (expected 1)' % (k, reads[0] - before))
before = reads[0]
tracker.UpdatePipeline(times[4])
check(vtk_tracker.GetCachedTimeIndex() == 4, 'back to step 4')
check(reads[0] - before == 5, 'stepping back read %d frames (expected 5: start over)' % (reads[0] - before))
out = servermanager.Fetch(tracker)
check(out.GetNumberOfPoints() > 100 and out.GetPointData().GetArray('Status') is not None,
      'output mesh with Status')
print('%d frames read in all; %s' % (reads[0], 'FAILED' if failures else 'passed'))
sys.stdout.flush()
os._exit(1 if failures else 0)  # skip ParaView 5.11's exit-time teardown
