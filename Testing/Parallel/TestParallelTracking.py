"""pvbatch under mpirun (any number of ranks, also 1): the Surface Tracker proxy on a .pvd series
read by ParaView's own reader, which splits the grid between the ranks, fetched to the client and
compared with the tracker run serially in this process (plain VTK, same reader class): the same
number of points, none stopped that the serial run moves, every point within 1e-9 of its serial
position (matched by initial position) and every point array equal. At the middle time, then the
last (continuing from the cache), then the middle again (going back restarts). With band flow
(the default) and rigid completion.

Usage: mpirun -np N pvbatch TestParallelTracking.py SCENE [SCENE ...]   (parallel_utils.SCENES)
Environment: SURFACETRACKING_PLUGIN (the plugin .so), PYTHONPATH with the surfacetracking package
and this folder, SURFACETRACKING_TEST_OUTPUT (where the series are written)."""
import os
import shutil
import sys
import tempfile

from paraview.simple import Delete, LoadPlugin, PVDReader, servermanager
from vtkmodules.vtkParallelCore import vtkMultiProcessController

import parallel_utils as pu

LoadPlugin(os.environ['SURFACETRACKING_PLUGIN'], remote=False, ns=globals())
controller = vtkMultiProcessController.GetGlobalController()
ranks = controller.GetNumberOfProcesses() if controller else 1
base = pu.output_base()
failures = []

for name in sys.argv[1:]:
    folder = tempfile.mkdtemp(prefix='parallel-%s-np%d-' % (name, ranks), dir=base)
    pvd, times = pu.write_series(name, folder)
    mid, end = times[len(times) // 2], times[-1]
    reader = PVDReader(FileName=pvd)
    source = reader
    if name == pu.FLUID:
        source = MetaballField(Input=reader, **pu.FLUID_FIELD)  # noqa: F821 (from the plugin)
    source.UpdatePipeline()  # as the GUI's Apply: the tracker's array list then knows the arrays
    for method_name, method in pu.DISTRIBUTED_METHODS.items():
        tracker = SurfaceTracker(Input=source)  # noqa: F821 (from the plugin)
        if method != pu.vtkSurfaceTracker.BAND_FLOW:
            tracker.VelocityMethod = method  # else the default
        references = {t: pu.serial_reference(pvd, t, method) for t in (mid, end)}
        for label, t in (('middle', mid), ('end', end), ('middle again', mid)):
            tracker.UpdatePipeline(t)
            result = servermanager.Fetch(tracker)
            report = {}
            problems = pu.compare(result, references[t], report=report)
            print('%s, %s, %d ranks, %s (t = %.4g): %d points (%s), largest distance %g%s: %s'
                  % (name, method_name, ranks, label, t, len(pu.owned_points(result)),
                     pu.status_summary(result), report.get('distance', float('nan')),
                     ' (bitwise)' if report.get('bitwise') else '',
                     'FAILED: ' + '; '.join(problems) if problems else 'equal to serial'))
            failures += ['%s %s %s: %s' % (name, method_name, label, p) for p in problems]
        Delete(tracker)
    if source is not reader:
        Delete(source)
    Delete(reader)
    if not any(f.startswith(name + ' ') for f in failures):
        shutil.rmtree(folder, ignore_errors=True)  # a failed scene's series stays, to look at

sys.stdout.flush()
if failures:
    # An uncaught exception makes pvbatch exit non-zero; sys.exit() would skip MPI_Finalize.
    raise SystemExit('FAILED:\n  ' + '\n  '.join(failures))
print('passed')  # and pvbatch ends normally, finalizing MPI on every rank
