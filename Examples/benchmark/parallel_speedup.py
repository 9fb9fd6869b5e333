"""Distributed tracking: the time of vtkSurfaceTracker on N MPI ranks (docs/PARALLEL.md), each
rank on vtkSMPTools' Sequential backend, on the benchmark's rotation scene (vtkPaperSceneSource
ROTATION -> vtkMetaballField on a G^3 grid, 120 frames per revolution, as surftrack_benchmark's
rotation-G), with the tracker's defaults (band flow; --method for another velocity method).

    mpirun -np 1 pvbatch --symmetric Examples/benchmark/parallel_speedup.py --grid 256
    mpirun -np 2 pvbatch --symmetric Examples/benchmark/parallel_speedup.py --grid 256
    /usr/bin/python3 Examples/benchmark/parallel_speedup.py --compare OUT/np1.npz OUT/np2.npz

Every rank asks for its piece (UpdateTimeStep(t, rank, N, 0)), as ParaView's pvbatch and
pvserver do. Printed per rank: the tracker's own execution time (the sum of its RequestData
passes, the field's computation upstream excluded; wall and this process's CPU time: on a loaded
machine the CPU time is what the rank's work cost) for the start and for the steps, the field's
(vtkMetaballField, on the rank's piece with ghost levels), the owned vertices, the bytes sent to
neighbouring ranks per step and the peak memory (max RSS); for a distributed run also the
per-phase times (vtkSurfaceTracker::GetDistributedPhaseSeconds). Rank 0 writes the owned points (sorted
by initial position) to OUT/npN.npz; --compare gives the largest distance between two runs.
Needs PYTHONPATH with the build's surfacetracking package."""
import argparse
import os
import resource
import subprocess
import sys
import time

import numpy as np


def compare(a, b):
    ra, rb = np.load(a), np.load(b)
    if ra['initial'].shape != rb['initial'].shape:
        print('different point counts: %d, %d' % (len(ra['initial']), len(rb['initial'])))
        return 1
    gap = np.abs(ra['initial'] - rb['initial']).max()
    d = np.linalg.norm(ra['points'] - rb['points'], axis=1).max()
    same = np.array_equal(ra['points'], rb['points'])
    print('%d points; initial positions differ by at most %g; largest distance %g (%s)'
          % (len(ra['points']), gap, d, 'bitwise equal' if same else 'not bitwise'))
    return 0 if d <= 1e-9 else 1


# --method: vtkSurfaceTracker's VelocityMethod values.
METHODS = {'normal': 0, 'total': 1, 'curvature': 2, 'rigid': 3, 'band': 4}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--grid', type=int, default=256)
    parser.add_argument('--steps', type=int, default=3, help='tracking steps after the start')
    parser.add_argument('--method', default='band', choices=sorted(METHODS),
                        help='velocity method (default band flow, the tracker\'s)')
    parser.add_argument('--out', default='out/parallel_speedup')
    parser.add_argument('--compare', nargs=2, metavar='NPZ')
    args = parser.parse_args()
    if args.compare:
        return compare(*args.compare)

    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkCommand, vtkSMPTools
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    from surfacetracking import vtkMetaballField, vtkPaperSceneSource, vtkSurfaceTracker

    vtkSMPTools.SetBackend('Sequential')
    controller = vtkMultiProcessController.GetGlobalController()
    rank = controller.GetLocalProcessId() if controller else 0
    ranks = controller.GetNumberOfProcesses() if controller else 1

    scene = vtkPaperSceneSource()
    scene.SetScene(vtkPaperSceneSource.ROTATION)
    scene.SetRevolutions(1.0)
    scene.SetFramesPerRevolution(120)
    field = vtkMetaballField()
    bounds = [0.0] * 6
    scene.GetSuggestedBounds(bounds)
    field.SetModelBounds(bounds)
    field.SetThreshold(scene.GetSuggestedThreshold())
    field.SetSampleDimensions(args.grid, args.grid, args.grid)
    field.SetInputConnection(scene.GetOutputPort())
    tracker = vtkSurfaceTracker()
    tracker.SetVelocityMethod(METHODS[args.method])
    tracker.SetInputConnection(field.GetOutputPort())

    # Execution time of each algorithm's own RequestData passes.
    spent = {'tracker': [], 'field': [], 'tracker cpu': [], 'field cpu': []}

    def timer(name):
        begin = [0.0, 0.0]

        def start(*_):
            begin[0], begin[1] = time.perf_counter(), time.process_time()

        def end(*_):
            spent[name].append(time.perf_counter() - begin[0])
            spent[name + ' cpu'].append(time.process_time() - begin[1])
        return start, end
    for name, alg in (('tracker', tracker), ('field', field)):
        start, end = timer(name)
        alg.AddObserver(vtkCommand.StartEvent, start)
        alg.AddObserver(vtkCommand.EndEvent, end)

    dt = 1.0 / 120
    load = os.getloadavg()[0]
    wall = time.perf_counter()
    tracker.UpdateTimeStep(0.0, rank, ranks, 0)
    start_tracker, start_field = sum(spent['tracker']), sum(spent['field'])
    start_cpu = sum(spent['tracker cpu'])
    sent0 = tracker.GetSentBytes()
    phases = range(vtkSurfaceTracker.GetNumberOfDistributedPhases())
    names = [vtkSurfaceTracker.GetDistributedPhaseName(p) for p in phases]

    def phase_times():
        return [tracker.GetDistributedPhaseSeconds(p, c) for p in phases for c in (False, True)]
    phases0 = phase_times()
    for v in spent.values():
        v.clear()
    tracker.UpdateTimeStep(args.steps * dt, rank, ranks, 0)
    wall = time.perf_counter() - wall
    steps_tracker, steps_field = sum(spent['tracker']), sum(spent['field'])
    steps_cpu = sum(spent['tracker cpu'])
    sent = (tracker.GetSentBytes() - sent0) / max(1, args.steps)
    out = tracker.GetOutput()
    ghosts = out.GetPointData().GetArray('vtkGhostType')
    if out.GetNumberOfPoints() > 0:
        X = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
        D = vtk_to_numpy(out.GetPointData().GetArray('Displacement'))
    else:  # an empty piece (a gathered run's other ranks)
        X = D = np.zeros((0, 3))
    owned = np.ones(len(X), bool) if ghosts is None else (vtk_to_numpy(ghosts) & 1) == 0
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    per = max(1, args.steps)
    values = [ranks, rank, owned.sum(), start_tracker, start_cpu, steps_tracker / per,
              steps_cpu / per, steps_field / per, start_field, sent, rss, wall, load]
    # The distributed run's phases: the start's, then the steps' (per step).
    values += phases0[0:2] + [(b - a) / per for a, b in zip(phases0, phase_times())][2:]
    pieces = [(X[owned], (X - D)[owned])]
    rows = [values]
    if controller and ranks > 1:
        from vtkmodules.util.numpy_support import numpy_to_vtk
        from vtkmodules.vtkCommonCore import vtkDoubleArray
        if rank != 0:
            controller.Send(numpy_to_vtk(np.array(values, float), deep=1), 0, 7201)
            # A leading count: an empty array would not arrive (a gathered run's empty piece).
            flat = np.concatenate([[len(pieces[0][0])], np.hstack(pieces[0]).ravel()])
            controller.Send(numpy_to_vtk(flat, deep=1), 0, 7202)
            return 0
        for r in range(1, ranks):
            a = vtkDoubleArray()
            controller.Receive(a, r, 7201)
            rows.append(list(vtk_to_numpy(a)))
            b = vtkDoubleArray()
            controller.Receive(b, r, 7202)
            v = vtk_to_numpy(b)[1:].reshape(-1, 6)
            pieces.append((v[:, :3], v[:, 3:]))
    header = ('ranks rank  owned start s start cpu  s/step cpu/step field s/step field0 s'
              '  bytes/step  RSS MiB    wall s  load')
    print('grid %d^3, %d steps, velocity method %s, Sequential backend per rank, %s; %s' % (
        args.grid, args.steps, args.method,
        'distributed' if tracker.GetDistributed() else 'not distributed (gathered or one rank)',
        subprocess.run(['uptime'], capture_output=True, text=True).stdout.strip()))
    print(header)
    for v in rows:
        print('%5d %4d %6d %7.2f %9.2f %7.3f %8.3f %12.3f %8.2f %11.0f %8.0f %9.2f %5.2f'
              % tuple(v[:13]))
    if ranks > 1 and tracker.GetDistributed():
        # Per rank, seconds of wall clock / CPU; the steps' phases per step. "exchanges" is the
        # time inside the messages and sums (transfer and waits), part of the other phases.
        print('distributed phases, s wall / s CPU (start: once; the others: per step)')
        print('rank ' + ' '.join('%15s' % n for n in names))
        for v in rows:
            t = v[13:]
            print('%4d ' % v[1] + ' '.join('%7.3f/%7.3f' % (t[2 * p], t[2 * p + 1])
                                           for p in phases))
    points = np.vstack([p for p, _ in pieces])
    initial = np.vstack([q for _, q in pieces])
    order = np.lexsort(initial.T[::-1])
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, 'np%d.npz' % ranks)
    np.savez(path, points=points[order], initial=initial[order])
    print('wrote', path)
    sys.stdout.flush()
    return 0


if __name__ == '__main__':
    code = main()
    if code:
        raise SystemExit(code)
