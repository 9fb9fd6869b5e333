"""Distributed remeshing under MPI (mpirun -np N pvbatch --symmetric): on each rank a
vtkSurfaceTracker with Remeshing on (band flow, the default method) asks for its piece; rank 0
appends the pieces and checks them against a serial run of its own. Remeshing runs in another
order than in serial (each process first remeshes its part with its boundary locked, then the
strips along the boundaries round by round, one process each, and with topology change the
regions wider than a strip each by one process, sent the field around them; docs/PARALLEL.md), so the
result is not the serial one to the bit; the test checks what must hold regardless:

- every rank tracked distributed, without a warning or an error (on the drop, the two warnings
  that say why a step differs from serial are accepted, see run()), and remeshed (splits,
  collapses or flips counted in the field data);
- nothing duplicated or lost: the owned points' TrackedPointId values are unique over the ranks,
  every triangle's corners are owned points of some rank, no edge has more than two triangles,
  and the closed scenes' meshes are closed;
- the connected components as the serial run's, the vertex count within 20 % of it (measured:
  within 3 % on the rotation and translation, 1772 and 1707 against 2056 on the SPH scene at 2
  and 3 ranks);
- triangle quality and distance to the surface near the serial run's (min-angle 1st percentile
  at most 2 degrees lower, 3 with topology change: measured 40.1-42.7 against 40.0-40.1 on the
  rotation and translation, 30.8 and 23.8 against 0.7 on the SPH scene, and on the drop with
  topology change at 3 ranks 37.8 against 40.2 with remeshing, 38.8 against 40.4 without: a
  process remeshes the regions it replaces with their boundary locked; the largest
  |SurfaceDistance| at most 1.5 times the serial's plus a hundredth of a cell);
- the carried arrays: a linear function of the input position painted on the surface stays that
  function of each vertex's carried input position (splits and topology change's transfer
  interpolate both alike: the difference is never larger than the start's, whose remeshing
  projects the points and takes them as the input positions), an integer label only takes
  values it had (never blended), texture coordinates stay finite;
- with topology change (the drop falling into the pool, rigid completion; with remeshing and
  alone), the mesh has the field's components at the end (the serial run's too), and counted
  topology events.

Usage: mpirun -np N pvbatch --symmetric TestParallelRemeshing.py SCENE [SCENE ...]"""
import os
import sys

import numpy as np
from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_INT, vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkFiltersCore import vtkAppendPolyData, vtkFlyingEdges3D

import parallel_utils as pu
sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'Python'))
from tracking_test_utils import Messages  # noqa: E402
from surfacetracking import vtkSurfaceTracker, vtkSurfaceMeshMeasures

controller, rank, ranks = pu.mpi_controller()
base = pu.output_base()
TAG = 4712
COEFFICIENTS = np.array([0.7, -0.3, 0.2])
failures = []


def painted_surface(field, t0):
    """The contour of the first frame with a linear function of the position (float), a label
    (int, the sign of x - centre) and texture coordinates."""
    field.UpdateTimeStep(t0)
    contour = vtkFlyingEdges3D()
    contour.SetInputData(field.GetOutputDataObject(0))
    contour.SetValue(0, vtkSurfaceTracker().GetIsoValue())
    contour.ComputeNormalsOff()
    contour.ComputeScalarsOff()
    contour.Update()
    surface = vtkPolyData()
    surface.DeepCopy(contour.GetOutput())
    X = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    linear = numpy_to_vtk(X @ COEFFICIENTS, deep=1)
    linear.SetName('linear')
    surface.GetPointData().AddArray(linear)
    label = numpy_to_vtk((X[:, 0] > X[:, 0].mean()).astype(np.int32) * 5 + 1, deep=1,
                         array_type=VTK_INT)
    label.SetName('label')
    surface.GetPointData().AddArray(label)
    uv = numpy_to_vtk(X[:, :2] - X[:, :2].min(axis=0), deep=1)
    uv.SetName('uv')
    surface.GetPointData().SetTCoords(uv)
    return surface


def tracker_on(field, surface, topology=False, remeshing=True):
    tracker = vtkSurfaceTracker()
    tracker.SetInputConnection(field.GetOutputPort())
    if surface is not None:
        tracker.SetSurfaceData(surface)
    tracker.SetRemeshing(remeshing)
    tracker.SetTopologyChange(topology)
    if topology:
        # Rigid completion: band flow's warps on the falling drop leave the 16 ghost levels at
        # some steps (a window miss, reported, also without remeshing), which this test is not
        # about.
        tracker.SetVelocityMethod(vtkSurfaceTracker.RIGID_COMPLETION)
    return tracker


def linear_error(mesh):
    """The largest difference, over the owned points, between the painted linear array and
    the same function of the point's carried input position (X - Displacement)."""
    keep = pu.owned_points(mesh)
    if len(keep) == 0 or mesh.GetPointData().GetArray('linear') is None:
        return 0.0
    X = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)[keep]
    D = array(mesh, 'Displacement')[keep]
    return float(np.abs(array(mesh, 'linear')[keep] - (X - D) @ COEFFICIENTS).max())


def fresh_components(field, t):
    """The connected components of the field's own contour at time t."""
    field.UpdateTimeStep(t)
    contour = vtkFlyingEdges3D()
    contour.SetInputData(field.GetOutputDataObject(0))
    contour.SetValue(0, vtkSurfaceTracker().GetIsoValue())
    contour.Update()
    return vtkSurfaceMeshMeasures.CountComponents(contour.GetOutput())


def array(mesh, name):
    return vtk_to_numpy(mesh.GetPointData().GetArray(name))


def min_angle_p1(mesh):
    quality = [0.0] * 5  # min angle, its 1st percentile, edge p1, median, p99
    vtkSurfaceMeshMeasures.MeasureQuality(mesh, quality)
    return quality[1]


def check(name, whole, reference, surface, spacing, start_error):
    """Failures of the appended pieces against the serial reference."""
    problems = []
    keep = pu.owned_points(whole)
    ids = array(whole, 'TrackedPointId')
    owned_ids = ids[keep]
    if len(np.unique(owned_ids)) != len(owned_ids):
        problems.append('%d owned points share a TrackedPointId'
                        % (len(owned_ids) - len(np.unique(owned_ids))))
    owned_set = set(owned_ids.tolist())
    cells = vtk_to_numpy(whole.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    tri = ids[cells]
    if not set(tri.ravel().tolist()) <= owned_set:
        problems.append('a triangle uses a point no rank owns')
    tri_sorted = np.sort(tri, axis=1)
    if len(np.unique(tri_sorted, axis=0)) != len(tri_sorted):
        problems.append('%d triangles output twice'
                        % (len(tri_sorted) - len(np.unique(tri_sorted, axis=0))))
    edges = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    _, uses = np.unique(edges, axis=0, return_counts=True)
    if (uses > 2).any():
        problems.append('%d edges with more than two triangles' % (uses > 2).sum())
    if name not in (pu.FLUID, pu.DROP) and (uses == 1).any():
        problems.append('%d border edges in a closed mesh' % (uses == 1).sum())
    n, m = len(keep), reference.GetNumberOfPoints()
    if abs(n - m) > 0.2 * m:
        problems.append('%d points, serial %d' % (n, m))
    # Components over the triangles by id (ghost copies joined to their owners).
    parent = {i: i for i in owned_set}

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    for a, b, c in tri:
        for u, v in ((a, b), (b, c)):
            ru, rv = find(u), find(v)
            if ru != rv:
                parent[ru] = rv
    count = len({find(i) for i in owned_set})
    serial_count = vtkSurfaceMeshMeasures.CountComponents(reference)
    if count != serial_count:
        problems.append('%d components, serial %d' % (count, serial_count))
    # Each triangle is output once (by the owner of its lowest id), so the appended pieces'
    # angles are the distributed mesh's.
    angle, serial_angle = min_angle_p1(whole), min_angle_p1(reference)
    if not angle >= serial_angle - (3.0 if name == pu.DROP else 2.0):
        problems.append('min-angle 1st percentile %.2f, serial %.2f' % (angle, serial_angle))
    d = np.abs(np.nan_to_num(array(whole, 'SurfaceDistance')[keep], nan=0.0)).max()
    ds = np.abs(np.nan_to_num(array(reference, 'SurfaceDistance'), nan=0.0)).max()
    if not d <= 1.5 * ds + 0.01 * spacing:
        problems.append('largest |SurfaceDistance| %g, serial %g' % (d, ds))
    fd = whole.GetFieldData()
    changed = sum(int(vtk_to_numpy(fd.GetArray(a)).sum()) if fd.GetArray(a) else 0
                  for a in ('RemeshSplits', 'RemeshCollapses', 'RemeshFlips'))
    if changed == 0:
        problems.append('nothing remeshed')
    summary = ('%d points (serial %d), %d components, min-angle p1 %.1f (serial %.1f), '
               '|SurfaceDistance| %.3g (serial %.3g), %d operations'
               % (n, m, count, angle, serial_angle, d, ds, changed))
    if surface is None:
        return problems, summary
    # Splits and topology change's transfer interpolate the linear array and the input position
    # alike, so their relation stays what the start left (whose remeshing projects the points
    # and takes them as the input positions).
    err = linear_error(whole)
    if not err <= start_error + 1e-12:
        problems.append('the linear array is off its input position by %g, at the start %g'
                        % (err, start_error))
    labels = set(np.unique(array(whole, 'label')[keep]).tolist())
    if not labels <= {1, 6}:
        problems.append('labels blended: %s' % sorted(labels))
    uv = whole.GetPointData().GetTCoords()
    if uv is None or not np.isfinite(vtk_to_numpy(uv)[keep]).all():
        problems.append('texture coordinates missing or not finite')
    return problems, summary


def run(name, field, surface, times, spacing, topology=False, remeshing=True):
    tracker = tracker_on(field, surface, topology, remeshing)
    messages = Messages(tracker)
    tracker.UpdateTimeStep(times[0], rank, ranks, 0)
    # The largest error over the ranks at the start (rank 0 gets every rank's).
    start = [linear_error(tracker.GetOutput())]
    if rank != 0:
        controller.Send(numpy_to_vtk(np.array(start), deep=1), 0, TAG + 1)
    else:
        for source in range(1, ranks):
            value = vtkDoubleArray()
            controller.Receive(value, source, TAG + 1)
            start.append(float(value.GetValue(0)))
    tracker.UpdateTimeStep(times[-1], rank, ranks, 0)
    if not tracker.GetDistributed():
        failures.append('%s: rank %d did not track distributed' % (name, rank))
    # On the tiny drop (36 x 36 x 40 points) two warnings are expected, and say why the run
    # differs from serial there: a lost vertex's recovery projecting more than 13 cells past its
    # box (beyond its stencil's reach in the 16 ghost levels, also with remeshing alone), and at
    # 3 ranks a topology region wider than any process's window, left for one step.
    expected = [w for w in messages.warnings if name == pu.DROP and (
        'fell outside their process' in w or 'regions where the mesh and the field disagree' in w)]
    unexpected = [w for w in messages.warnings if w not in expected] + messages.errors
    if unexpected:
        failures.append('%s: rank %d said %s' % (name, rank, unexpected))
    piece = vtkPolyData()
    piece.DeepCopy(tracker.GetOutput())
    if rank != 0:
        controller.Send(piece, 0, TAG)
        return
    append = vtkAppendPolyData()
    append.AddInputData(piece)
    sizes = [piece.GetNumberOfPoints()]
    for source in range(1, ranks):
        other = vtkPolyData()
        controller.Receive(other, source, TAG)
        sizes.append(other.GetNumberOfPoints())
        append.AddInputData(other)
    append.Update()
    whole = append.GetOutput()
    serial = tracker_on(field, surface, topology, remeshing)
    serial.UpdateTimeStep(times[-1])
    problems, summary = check(name, whole, serial.GetOutput(), surface, spacing, max(start))
    if topology:
        fields = fresh_components(field, times[-1])
        if vtkSurfaceMeshMeasures.CountComponents(serial.GetOutput()) != fields:
            problems.append('the serial run has not the field\'s %d components' % fields)
        fd = whole.GetFieldData()
        events = int(vtk_to_numpy(fd.GetArray('TopologyEvents')).sum())
        if events == 0:
            problems.append('no topology event')
        summary += ', %d topology events, the field %d components' % (events, fields)
    if expected:
        summary += ', warned (rank 0): %s' % '; '.join(
            w.split('): ', 1)[-1].split(':', 1)[-1][:90].strip() + '...' for w in expected)
    print('%s, %s, %s, %d ranks, pieces of %s points: %s: %s'
          % (name, ' and '.join(w for w, on in (('remeshing', remeshing),
                                                 ('topology change', topology)) if on),
             'contoured start' if surface is None else 'painted surface', ranks,
             '+'.join(map(str, sizes)), summary,
             'FAILED: ' + '; '.join(problems) if problems else 'invariants hold'))
    failures.extend('%s: %s' % (name, p) for p in problems)


for name in sys.argv[1:]:
    folder = os.path.join(base, 'parallel-remeshing-%s-np%d' % (name, ranks))
    if rank == 0 and name not in (pu.FLUID, pu.DROP):
        pu.write_series(name, folder)
    controller.Barrier()
    pvd = pu.fluid_series(name) if name in (pu.FLUID, pu.DROP) else os.path.join(folder, 'field.pvd')
    reader = vtkPVDReader()
    reader.SetFileName(pvd)
    reader.UpdateInformation()
    times = list(reader.GetOutputInformation(0).Get(SDDP.TIME_STEPS()))
    field = pu.field_of(reader, pvd)
    field.UpdateTimeStep(times[0])
    image = field.GetOutputDataObject(0)
    spacing = float(np.mean(image.GetSpacing()))
    # The painted Surface input, and for the rotation also the contoured start (no Surface);
    # the drop with topology change as well.
    for surface in (painted_surface(field, times[0]),) + ((None,) if name == 'rotation' else ()):
        run(name, field, surface, times, spacing, topology=name == pu.DROP)
    if name == pu.DROP:  # topology change alone (its seams remeshed, as in serial)
        run(name, field, painted_surface(field, times[0]), times, spacing, topology=True,
            remeshing=False)

sys.stdout.flush()
if failures:
    raise SystemExit('FAILED:\n  ' + '\n  '.join(failures))
if rank == 0:
    print('passed')
