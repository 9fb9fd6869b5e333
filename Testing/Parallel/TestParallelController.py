"""Plain VTK under MPI (mpirun -np N pvbatch --symmetric: every rank runs this script, and the
global controller is ParaView's vtkMPIController): on each rank a vtkSurfaceTracker on ParaView's
PVD reader class asks for its piece (UpdateTimeStep(t, rank, N, 0)); the pieces are sent to rank 0
through the controller, which compares their union with a serial run of its own (piece 0 of 1):
the same number of points, every point within 1e-9, every point array equal, with band flow (the
default) and rigid completion, without a warning or an error; every rank checks that it tracked
distributed (not gathered), also with topology change on the rotation.

Usage: mpirun -np N pvbatch --symmetric TestParallelController.py SCENE [SCENE ...]"""
import os
import shutil
import sys

from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkFiltersCore import vtkAppendPolyData

import parallel_utils as pu
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'Python'))
from tracking_test_utils import Messages  # noqa: E402
from surfacetracking import vtkSurfaceTracker

controller, rank, ranks = pu.mpi_controller()
base = pu.output_base()
TAG = 4711
failures = []

for name in sys.argv[1:]:
    folder = os.path.join(base, 'parallel-controller-%s-np%d' % (name, ranks))
    if rank == 0 and name != pu.FLUID:
        pu.write_series(name, folder)
    controller.Barrier()  # the series is written before any rank reads it
    pvd = pu.fluid_series() if name == pu.FLUID else os.path.join(folder, 'field.pvd')
    reader = vtkPVDReader()
    reader.SetFileName(pvd)
    reader.UpdateInformation()
    times = list(reader.GetOutputInformation(0).Get(SDDP.TIME_STEPS()))
    field = pu.field_of(reader, pvd)  # kept alive while the trackers run
    pieces, sent = {}, {}
    for method_name, method in pu.DISTRIBUTED_METHODS.items():
        tracker = vtkSurfaceTracker()
        tracker.SetInputConnection(field.GetOutputPort())
        if method != vtkSurfaceTracker.BAND_FLOW:
            tracker.SetVelocityMethod(method)  # else the default
        messages = Messages(tracker)
        tracker.UpdateTimeStep(times[-1], rank, ranks, 0)
        if not tracker.GetDistributed():
            failures.append('%s, %s: rank %d did not track distributed' % (name, method_name, rank))
        # No field evaluation outside the ghost levels, no vertex stranded (the warning of a run
        # that may differ from serial), no error. Except one: rigid completion on the tiny SPH
        # scene steps up to 5-8 times its fastest particle's move (several cells), so a change of
        # round-off can put one of its stencils past the 16 ghost levels at some step; that
        # warning is allowed there, and the comparison with serial below still holds it to 1e-9.
        expected = [w for w in messages.warnings if name == pu.FLUID and
                    method == vtkSurfaceTracker.RIGID_COMPLETION and
                    'fell outside their process' in w]
        unexpected = [w for w in messages.warnings if w not in expected] + messages.errors
        if unexpected:
            failures.append('%s, %s: rank %d said %s' % (name, method_name, rank, unexpected))
        pieces[method_name] = vtkPolyData()
        pieces[method_name].DeepCopy(tracker.GetOutput())
        sent[method_name] = tracker.GetSentBytes()
    # Remeshing and topology change run distributed too (TestParallelRemeshing.py checks them).
    for options in ({'TopologyChange': True},) if name == 'rotation' else ():
        changing = vtkSurfaceTracker()
        changing.SetInputConnection(field.GetOutputPort())
        for key, value in options.items():
            getattr(changing, 'Set' + key)(value)
        changing.UpdateTimeStep(times[1], rank, ranks, 0)
        if not changing.GetDistributed():
            failures.append('%s with %s: rank %d did not track distributed'
                            % (name, options, rank))
    if rank != 0:
        for method_name in pu.DISTRIBUTED_METHODS:
            controller.Send(pieces[method_name], 0, TAG)
        continue
    passed = True
    for method_name, method in pu.DISTRIBUTED_METHODS.items():
        append = vtkAppendPolyData()
        append.AddInputData(pieces[method_name])
        received = []
        for source in range(1, ranks):
            other = vtkPolyData()
            controller.Receive(other, source, TAG)
            received.append(other)
            append.AddInputData(other)
        append.Update()
        whole = append.GetOutput()
        report = {}
        problems = pu.compare(whole, pu.serial_reference(pvd, times[-1], method), report=report)
        print('%s, %s, %d ranks, pieces of %s points, largest distance %g%s, %d bytes sent by '
              'rank 0: %s'
              % (name, method_name, ranks,
                 '+'.join(str(p.GetNumberOfPoints()) for p in [pieces[method_name]] + received),
                 report.get('distance', float('nan')), ' (bitwise)' if report.get('bitwise') else '',
                 sent[method_name],
                 'FAILED: ' + '; '.join(problems) if problems else 'equal to serial'))
        failures += ['%s, %s: %s' % (name, method_name, p) for p in problems]
        passed = passed and not problems
    if passed:
        # Every rank has read the series (they sent their pieces): a passed scene's goes.
        shutil.rmtree(folder, ignore_errors=True)

sys.stdout.flush()
if failures:
    raise SystemExit('FAILED:\n  ' + '\n  '.join(failures))
if rank == 0:
    print('passed')
