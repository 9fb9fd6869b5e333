"""pvbatch: a particle series as a ParaView user meets it: PVD reader of the tiny SPH scene's
.vtp particles -> Metaball Field with its default, automatic bounds -> Surface Tracker.

Checks: Metaball Field's ModelBounds default is automatic (all zero); its grid holds every
particle's support at every time step plus the margin and is the same at every step; finding
the bounds reads each frame once, after which a step forward reads one frame; the tracker
tracks the mesh through the series."""
import os
import sys

import numpy as np
from paraview.simple import LoadPlugin, PVDReader, servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand

LoadPlugin(os.environ['SURFACETRACKING_PLUGIN'], remote=False, ns=globals())
PVD = os.path.join(os.environ['SURFACETRACKING_DATA'], 'Fluids', 'tiny', 'particles.pvd')
R = 0.01  # the scene's particle radius
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print('FAIL:', what)


reader = PVDReader(FileName=PVD)
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
check(len(times) == 26, '26 frames (%d)' % len(times))
reads = [0]
reader.GetClientSideObject().AddObserver(
    vtkCommand.EndEvent, lambda *a: reads.__setitem__(0, reads[0] + 1))

field = MetaballField(Input=reader, DefaultRadius=3 * R, Threshold=0.4, SampleSpacing=R)
check(list(field.ModelBounds) == [0.0] * 6, 'ModelBounds default automatic: %s'
      % list(field.ModelBounds))
field.UpdatePipeline(times[0])
check(reads[0] == len(times), 'the automatic bounds read each frame once (%d reads)' % reads[0])

support = np.array([np.inf, -np.inf] * 3)
grids = set()
for t in times:
    reader.UpdatePipeline(t)
    x = vtk_to_numpy(servermanager.Fetch(reader).GetPoints().GetData())
    support[0::2] = np.minimum(support[0::2], x.min(0) - 3 * R)
    support[1::2] = np.maximum(support[1::2], x.max(0) + 3 * R)
    field.UpdatePipeline(t)
    info = field.GetDataInformation()
    grids.add((tuple(info.GetBounds()), tuple(info.GetExtent())))
check(len(grids) == 1, 'one grid at every time step (%d)' % len(grids))
b = np.array(next(iter(grids))[0])
check(np.all(b[0::2] <= support[0::2] - 4 * R + 1e-9) and
      np.all(b[1::2] >= support[1::2] + 4 * R - 1e-9),
      'grid %s holds the support %s plus 4 cells' % (b, support))

tracker = SurfaceTracker(Input=field)
tracker.UpdatePipeline(times[0])
for k in range(1, 6):
    before = reads[0]
    tracker.UpdatePipeline(times[k])
    check(reads[0] - before <= 1, 'step %d read %d frames (at most 1)' % (k, reads[0] - before))
out = servermanager.Fetch(tracker)
check(out.GetNumberOfPoints() > 300 and out.GetPointData().GetArray('Status') is not None,
      'tracked mesh with Status (%d points)' % out.GetNumberOfPoints())
t = out.GetFieldData().GetArray('TrackedTime')
check(t is not None and abs(t.GetValue(0) - times[5]) < 1e-9, 'tracked to the 6th frame')
print('%d frames read in all; %s' % (reads[0], 'FAILED' if failures else 'passed'))
sys.stdout.flush()
os._exit(1 if failures else 0)  # skip ParaView 5.11's exit-time teardown
