"""Helpers of the robustness tests: each case runs in a forked child (so that a crash or a hang
fails that case only, with its signal or its time limit named), and the invariants every output
of vtkSurfaceTracker must satisfy, whatever its input.

The invariants (docs/ROBUSTNESS.md):
 - every point of the output and every numeric point, cell and field array is finite, except the
   points of a given mesh that are themselves non-finite: those stay as given, with Status 2;
 - the tracker's arrays are all there, one tuple per point, and Status is in {0, 1, 2, 3};
 - every point and cell array of the given mesh is still there (by name and component count).
"""
import os
import pickle
import signal
import sys
import time
import traceback

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'Python'))
from tracking_test_utils import FunctionImageSource, Messages, metaball  # noqa: E402,F401

from vtkmodules.vtkCommonCore import vtkDataArray, vtkDoubleArray, vtkIntArray  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPolyData  # noqa: E402
from vtkmodules.vtkCommonExecutionModel import (  # noqa: E402
    vtkStreamingDemandDrivenPipeline as SDDP)
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

from surfacetracking import vtkSurfaceTracker  # noqa: E402

ADDED_ARRAYS = {'Velocity': 3, 'NormalSpeed': 1, 'Residual': 1, 'Determinacy': 1,
                'SurfaceDistance': 1, 'FairingDisplacement': 1, 'Displacement': 3, 'Status': 1}
STATUS_VALUES = {0, 1, 2, 3}
IN_POINT_ARRAY = 'InPointLabel'
IN_CELL_ARRAY = 'InCellLabel'


class CaseFailed(AssertionError):
    pass


def run_isolated(case, timeout):
    """Runs case() in a forked child, at most `timeout` seconds. Returns (outcome, value,
    seconds): outcome 'ok' (value: what case returned, picklable), 'failed' (value: the
    child's traceback), 'crash' (value: the signal name) or 'hang' (value: None; the child is
    killed)."""
    read_end, write_end = os.pipe()
    start = time.monotonic()
    pid = os.fork()
    if pid == 0:
        os.close(read_end)
        try:
            payload = ('ok', case())
        except BaseException:  # noqa: B902 - report everything, including SystemExit
            payload = ('failed', traceback.format_exc())
        try:
            data = pickle.dumps(payload)
        except Exception:
            data = pickle.dumps(('failed', 'unpicklable result: ' + traceback.format_exc()))
        with os.fdopen(write_end, 'wb') as f:
            f.write(data)
        os._exit(0)
    os.close(write_end)
    chunks = []
    os.set_blocking(read_end, False)
    status = None
    while True:
        try:
            chunk = os.read(read_end, 1 << 16)
            if chunk:
                chunks.append(chunk)
        except BlockingIOError:
            pass
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() - start > timeout:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            os.close(read_end)
            return 'hang', None, time.monotonic() - start
        time.sleep(0.002)
    seconds = time.monotonic() - start
    os.set_blocking(read_end, True)
    while True:
        chunk = os.read(read_end, 1 << 16)
        if not chunk:
            break
        chunks.append(chunk)
    os.close(read_end)
    if os.WIFSIGNALED(status):
        return 'crash', signal.Signals(os.WTERMSIG(status)).name, seconds
    if not chunks:
        return 'crash', 'exit status %d without a result' % os.WEXITSTATUS(status), seconds
    outcome, value = pickle.loads(b''.join(chunks))
    return outcome, value, seconds


def labelled(mesh):
    """A deep copy of mesh with an int point array and a double cell array added (values =
    ids), so that their pass-through can be checked."""
    out = vtkPolyData()
    out.DeepCopy(mesh)
    n, nc = out.GetNumberOfPoints(), out.GetNumberOfCells()
    p = vtkIntArray()
    p.SetName(IN_POINT_ARRAY)
    p.SetNumberOfTuples(n)
    for i in range(n):
        p.SetValue(i, i)
    out.GetPointData().AddArray(p)
    c = vtkDoubleArray()
    c.SetName(IN_CELL_ARRAY)
    c.SetNumberOfComponents(2)
    c.SetNumberOfTuples(nc)
    for i in range(nc):
        c.SetTuple2(i, i, -i)
    out.GetCellData().AddArray(c)
    return out


def points_of(poly):
    if poly.GetPoints() is None or poly.GetNumberOfPoints() == 0:
        return np.zeros((0, 3))
    return vtk_to_numpy(poly.GetPoints().GetData()).astype(float).copy()


CHECKED = [0]  # outputs checked in this process


def check_empty_output_arrays(out, mesh):
    """An empty output from a warning (no triangles to track) still names every array: the
    tracker's and the given mesh's point and cell arrays, with no tuples."""
    if out.GetNumberOfPoints() != 0:
        raise CaseFailed('expected an empty output')
    pd, cd = out.GetPointData(), out.GetCellData()
    for name, comps in ADDED_ARRAYS.items():
        a = pd.GetArray(name)
        if a is None or a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != 0:
            raise CaseFailed('empty output: array %s missing or not empty' % name)
    for given, got in ((mesh.GetPointData(), pd), (mesh.GetCellData(), cd)):
        for i in range(given.GetNumberOfArrays()):
            name = given.GetArrayName(i)
            if got.GetAbstractArray(name) is None:
                raise CaseFailed('empty output: input array %s lost' % name)


def check_output(out, mesh=None, empty_ok=False):
    """Asserts the invariants on a tracker output; mesh: the given mesh (or None). Returns a
    summary dict (points, cells, status counts, non-finite given points)."""
    CHECKED[0] += 1
    n = out.GetNumberOfPoints()
    summary = {'points': n, 'cells': out.GetNumberOfCells(), 'status': {}}
    if n == 0:
        if not empty_ok:
            raise CaseFailed('empty output')
        return summary
    X = points_of(out)
    bad_given = np.zeros(n, dtype=bool)
    if mesh is not None and mesh.GetNumberOfPoints() == n:
        bad_given = ~np.isfinite(points_of(mesh)).all(axis=1)
    summary['non_finite_given'] = int(bad_given.sum())
    bad = ~np.isfinite(X).all(axis=1)
    if (bad & ~bad_given).any():
        raise CaseFailed('%d non-finite output points (first ids %s)'
                         % ((bad & ~bad_given).sum(), np.nonzero(bad & ~bad_given)[0][:5]))
    pd = out.GetPointData()
    for name, comps in ADDED_ARRAYS.items():
        a = pd.GetArray(name)
        if a is None:
            raise CaseFailed('output array %s missing' % name)
        if a.GetNumberOfComponents() != comps or a.GetNumberOfTuples() != n:
            raise CaseFailed('output array %s has %d x %d values, expected %d x %d'
                             % (name, a.GetNumberOfTuples(), a.GetNumberOfComponents(), n, comps))
    status = vtk_to_numpy(pd.GetArray('Status'))
    values, counts = np.unique(status, return_counts=True)
    summary['status'] = {int(v): int(c) for v, c in zip(values, counts)}
    if not set(summary['status']) <= STATUS_VALUES:
        raise CaseFailed('Status values %s outside {0,1,2,3}' % sorted(summary['status']))
    if bad_given.any() and not (status[bad_given] == 2).all():
        raise CaseFailed('non-finite given points without Status 2')
    for data, kind in ((out.GetPointData(), 'point'), (out.GetCellData(), 'cell'),
                       (out.GetFieldData(), 'field')):
        for i in range(data.GetNumberOfArrays()):
            a = data.GetAbstractArray(i)
            if isinstance(a, vtkDataArray) and a.GetNumberOfTuples() > 0:
                v = vtk_to_numpy(a)
                bad = ~np.isfinite(v) if v.dtype.kind == 'f' else np.zeros(v.shape, bool)
                if kind == 'point' and a.GetName() == 'SurfaceDistance':
                    bad &= ~np.isnan(v)  # NaN where it cannot be computed (never +-inf)
                if bad.any():
                    raise CaseFailed('non-finite values in %s array %s' % (kind, a.GetName()))
    if mesh is not None:
        for src, dst, kind in ((mesh.GetPointData(), out.GetPointData(), 'point'),
                               (mesh.GetCellData(), out.GetCellData(), 'cell')):
            for i in range(src.GetNumberOfArrays()):
                a = src.GetAbstractArray(i)
                b = dst.GetAbstractArray(a.GetName())
                if b is None:
                    raise CaseFailed('input %s array %s lost' % (kind, a.GetName()))
                if b.GetNumberOfComponents() != a.GetNumberOfComponents():
                    raise CaseFailed('input %s array %s changed components' % (kind, a.GetName()))
        if out.GetCellData().GetArray(IN_CELL_ARRAY) is not None:
            if out.GetCellData().GetArray(IN_CELL_ARRAY).GetNumberOfTuples() != summary['cells']:
                raise CaseFailed('input cell array has the wrong length')
    return summary


def tracked_time(out):
    a = out.GetFieldData().GetArray('TrackedTime')
    return None if a is None else a.GetValue(0)


class ImageEditSource(FunctionImageSource):
    """FunctionImageSource whose output image is then changed by edit(image, t): extra or
    replaced arrays, removed scalars."""

    def __init__(self, func, times, edit, **kw):
        FunctionImageSource.__init__(self, func, times, **kw)
        self.edit = edit

    def RequestData(self, request, inInfo, outInfo):
        FunctionImageSource.RequestData(self, request, inInfo, outInfo)
        info = outInfo.GetInformationObject(0)
        t = info.Get(SDDP.UPDATE_TIME_STEP()) if info.Has(SDDP.UPDATE_TIME_STEP()) else 0.0
        self.edit(vtkImageData.GetData(outInfo), t)
        return 1


KEEP = []  # every source given to new_tracker: a collected Python source crashes its consumer


def new_tracker(field=None, mesh=None, **params):
    """A vtkSurfaceTracker on the field source (an algorithm, kept alive; None: unconnected),
    with mesh (or none) and Set<Name>(value) for each parameter; returns (tracker, messages)."""
    tracker = vtkSurfaceTracker()
    if field is not None:
        KEEP.append(field)
        tracker.SetInputConnection(field.GetOutputPort())
    if mesh is not None:
        tracker.SetSurfaceData(mesh)
    for name, value in params.items():
        getattr(tracker, 'Set' + name)(value)
    return tracker, Messages(tracker)
