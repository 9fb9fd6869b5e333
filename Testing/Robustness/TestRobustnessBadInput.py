"""vtkSurfaceTracker on bad input: every case has a documented outcome (docs/ROBUSTNESS.md):
a clear message (the captured error/warning text is checked), a defined output, no crash, no
hang (each case runs in a forked child with a time limit), and the invariants of
robustness_utils.check_output (finite output, Status in {0,1,2,3}, every array of the given mesh
still there).

The field, unless a case says otherwise: one metaball (radius 1, threshold 0.3, surface radius
0.574) whose centre moves along x as -0.2 + 0.4 t, sampled on 32^3 points over [-1, 1]^3 at
t = 0, 0.1, 0.2. The given mesh, unless a case says otherwise: a UV sphere of radius 0.6 about
the ball's first centre, with a point and a cell array added.

Run: PYTHONPATH=<build>/lib/python3.11/site-packages /usr/bin/python3 TestRobustnessBadInput.py
"""
import os
import sys
import time
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from robustness_utils import (  # noqa: E402
    CHECKED, FunctionImageSource, ImageEditSource, Messages, check_empty_output_arrays,
    check_output,
    labelled, metaball, new_tracker, points_of, run_isolated, tracked_time)

from vtkmodules.vtkCommonCore import (  # noqa: E402
    vtkDoubleArray, vtkIdList, vtkPoints, vtkStringArray)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkCommonMath import vtkMatrix3x3  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkStripper  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402

from surfacetracking import vtkSurfaceTracker  # noqa: E402

TIME_LIMIT = 30.0  # seconds per case; the slowest (10000 fairing passes) takes about 5
SPEED = 0.4        # of the ball along x
TIMES = [0.0, 0.1, 0.2]
RESULTS = []       # (case, outcome, seconds, summary or reason): the table printed at the end


def ball(t_x=lambda t: -0.2 + SPEED * t):
    return metaball(t_x, lambda t: 0.0, lambda t: 0.0)


def ball_source(times=TIMES, func=None, **kw):
    return FunctionImageSource(func or ball(), times, **kw)


def sphere_mesh(center=(-0.2, 0.0, 0.0), radius=0.6, resolution=16):
    s = vtkSphereSource()
    s.SetCenter(*center)
    s.SetRadius(radius)
    s.SetThetaResolution(resolution)
    s.SetPhiResolution(resolution)
    s.Update()
    return labelled(s.GetOutput())


def mesh_from(points, cells):
    """A vtkPolyData of polygons (lists of point ids) on the given points, labelled."""
    poly = vtkPolyData()
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=1))
    poly.SetPoints(pts)
    polys = vtkCellArray()
    for c in cells:
        ids = vtkIdList()
        for i in c:
            ids.InsertNextId(int(i))
        polys.InsertNextCell(ids)
    poly.SetPolys(polys)
    return labelled(poly)


def sphere_arrays(mesh):
    """Points and triangles of a vtkPolyData of triangles."""
    conn = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return points_of(mesh), [list(c) for c in conn]


def run(tracker, t=TIMES[-1]):
    tracker.UpdateTimeStep(t)
    return tracker.GetOutput()


def mean_dx(out, mask=None):
    d = vtk_to_numpy(out.GetPointData().GetArray('Displacement'))[:, 0]
    return float(d.mean() if mask is None else d[mask].mean())


def expected_dx(method, seconds=0.2):
    """Mean x displacement of the sphere's vertices after the ball moved SPEED * seconds: the
    normal velocity (method 0) moves each vertex by (d.n) n, a third of d on average over the
    sphere; the other methods recover the whole translation."""
    return SPEED * seconds / 3 if method == vtkSurfaceTracker.NORMAL_VELOCITY else SPEED * seconds


def has(messages, *words):
    return any(all(w in m for w in words) for m in messages)


def track_ball(t=TIMES[-1], times=TIMES, mesh=None, **properties):
    """The moving ball (at `times`) tracked from `mesh` (default: the sphere mesh) to t:
    (output, messages, mesh)."""
    mesh = sphere_mesh() if mesh is None else mesh
    tracker, msg = new_tracker(ball_source(times=times), mesh, **properties)
    return run(tracker, t), msg, mesh


def emptied(mesh, warnings, not_warned=()):
    """The moving ball tracked from a mesh with no triangles to track: checks each of `warnings`
    is given and none of `not_warned`, and that the empty output keeps every array of the mesh;
    returns the case's summary."""
    tracker, msg = new_tracker(ball_source(), mesh)
    out = run(tracker)
    for words in warnings:
        assert has(msg.warnings, words), msg.warnings
    for words in not_warned:
        assert not has(msg.warnings, words), msg.warnings
    check_empty_output_arrays(out, mesh)
    return summary(out, msg, empty_ok=True)


def rejected(src, mesh=None, words=(), array=None, association=0, empty=True):
    """Runs a tracker on src (and mesh) with the field array `array` if given, checks that an
    error holds every one of `words` and, if `empty`, that the output has no points; returns the
    case's summary."""
    tracker, msg = new_tracker(src, mesh)
    if array is not None:
        tracker.SetInputArrayToProcess(0, 0, 0, association, array)
    out = run(tracker)
    assert has(msg.errors, *words), msg.errors
    assert not empty or out.GetNumberOfPoints() == 0, out.GetNumberOfPoints()
    return summary(out, msg, empty_ok=True)


class Case(unittest.TestCase):
    """Each test runs its case in a forked child; the case does its own checks and returns a
    summary for the table."""

    def run_case(self, case, time_limit=TIME_LIMIT):
        name = self.id().split('.')[-1]
        outcome, value, seconds = run_isolated(case, time_limit)
        RESULTS.append((name, outcome, seconds, value if outcome == 'ok' else
                        str(value).strip().split('\n')[-1][:300]))
        if outcome == 'hang':
            self.fail('%s: no result after %.0f s (hang)' % (name, time_limit))
        if outcome == 'crash':
            self.fail('%s: the process died (%s)' % (name, value))
        if outcome == 'failed':
            self.fail('%s failed in the child:\n%s' % (name, value))
        return value


def summary(out, msg, mesh=None, empty_ok=False, **extra):
    s = check_output(out, mesh, empty_ok=empty_ok)
    s['errors'] = [m.split('\n')[1] if '\n' in m else m for m in msg.errors]
    s['warnings'] = [m.split('\n')[1] if '\n' in m else m for m in msg.warnings]
    s['tracked_time'] = tracked_time(out)
    s['checked'] = CHECKED[0]
    s.update(extra)
    return s


# ------------------------------------------------------------------------------------------------
class FieldInputTest(Case):
    def test_missing_field_connection(self):
        def case():
            tracker, msg = new_tracker(None, sphere_mesh())
            pipeline = Messages(tracker.GetExecutive())
            out = run(tracker)
            assert has(pipeline.errors, 'Input port 0', 'has 0 connections'), pipeline.errors
            assert out.GetNumberOfPoints() == 0
            msg.errors += pipeline.errors
            return summary(out, msg, empty_ok=True)
        self.run_case(case)

    def test_field_without_point_arrays(self):
        def case():
            src = ImageEditSource(ball(), TIMES, lambda img, t: img.GetPointData().Initialize())
            return rejected(src, words=['no point scalars'])
        self.run_case(case)

    def test_no_active_scalars(self):
        def case():
            def edit(img, t):
                a = img.GetPointData().GetScalars()
                img.GetPointData().SetScalars(None)
                img.GetPointData().AddArray(a)
            src = ImageEditSource(ball(), TIMES, edit)
            tracker, msg = new_tracker(src)
            out = run(tracker)
            assert has(msg.errors, 'no point scalars', 'SetInputArrayToProcess'), msg.errors
            # Naming the array makes it work.
            tracker.SetInputArrayToProcess(0, 0, 0, 0, 'f')
            msg.clear()
            out = run(tracker)
            assert not msg.errors and out.GetNumberOfPoints() > 100, msg.errors
            return summary(out, msg)
        self.run_case(case)

    def test_missing_named_array(self):
        # Issue 11, item 7: the error names the missing array and the arrays there are.
        def case():
            return rejected(ball_source(), sphere_mesh(),
                            ["no numeric array named 'no_such_array'", "arrays: 'f'"],
                            'no_such_array')
        self.run_case(case)

    def three_components(self, active):
        def case():
            def edit(img, t):
                f = vtk_to_numpy(img.GetPointData().GetScalars())
                v = numpy_to_vtk(np.ascontiguousarray(np.stack([f, f, f], axis=1)), deep=1)
                v.SetName('v3')
                if active:
                    img.GetPointData().SetScalars(v)
                else:
                    img.GetPointData().AddArray(v)
            src = ImageEditSource(ball(), TIMES, edit)
            return rejected(src, sphere_mesh(), ["'v3' has 3 components; it needs 1"],
                            None if active else 'v3')
        return case

    def test_three_component_scalars_active(self):
        self.run_case(self.three_components(True))

    def test_three_component_scalars_named(self):
        self.run_case(self.three_components(False))

    def test_string_array(self):
        def case():
            def edit(img, t):
                a = vtkStringArray()
                a.SetName('labels')
                a.SetNumberOfValues(img.GetNumberOfPoints())
                for i in range(0, img.GetNumberOfPoints(), 97):
                    a.SetValue(i, 'x%d' % i)
                img.GetPointData().AddArray(a)
            src = ImageEditSource(ball(), TIMES, edit)
            return rejected(src, sphere_mesh(), ["no numeric array named 'labels'"], 'labels')
        self.run_case(case)

    # Bug 2 of docs/ROBUSTNESS.md, fixed: an array whose tuple count is not the grid's point
    # count made GridField throw, uncaught (SIGABRT); now an error.
    def test_cell_scalars(self):
        def case():
            def edit(img, t):
                c = vtkDoubleArray()
                c.SetName('c')
                c.SetNumberOfTuples(img.GetNumberOfCells())
                c.Fill(1.0)
                img.GetCellData().SetScalars(c)
            src = ImageEditSource(ball(), TIMES, edit)
            return rejected(src, sphere_mesh(), ["'c'"], 'c', association=1)  # cell data
        self.run_case(case)

    def test_numeric_types(self):
        # Any numeric type: values scaled into its range, the iso value with them.
        types = {np.int8: (100.0, 0.0), np.uint8: (200.0, 0.3), np.int16: (1e4, 0.0),
                 np.uint16: (6e4, 0.3), np.int32: (1e6, 0.0), np.uint32: (1e9, 0.3),
                 np.int64: (1e12, 0.0), np.uint64: (1e12, 0.3), np.float32: (1.0, 0.0),
                 np.float64: (1.0, 0.0)}

        # A quantised field is a staircase: 8-bit fields (100 or 200 levels over the ball) move
        # the mesh at about half the speed, 16-bit ones slower than 32-bit; 32 bits and up are
        # exact. Measured mean x displacement (exact 0.080):
        #   curvature invariance: int8 0.040, uint8 0.032, int16 0.063, uint16 0.079;
        #   rigid completion (the default): int8 0.028, uint8 0.026, int16 0.028, uint16 0.076.
        # Rigid completion is worse here: it fits the neighbourhood to the level-set and
        # curvature rows only, and the curvature rows (third derivatives of a staircase) are
        # noise; curvature invariance keeps the total-velocity rows (second derivatives).
        tolerances = {vtkSurfaceTracker.CURVATURE_INVARIANCE: {1: 0.06, 2: 0.025},
                      vtkSurfaceTracker.RIGID_COMPLETION: {1: 0.06, 2: 0.06}}

        def case():
            results = {}
            for method, tolerance_of in tolerances.items():
                for dtype, (scale, shift) in types.items():
                    def f(x, y, z, t, scale=scale, shift=shift):
                        return scale * np.maximum(ball()(x, y, z, t) + shift, -0.3 + shift)
                    src = FunctionImageSource(f, TIMES, dtype=dtype)
                    tracker, msg = new_tracker(src, IsoValue=scale * shift, VelocityMethod=method)
                    out = run(tracker)
                    s = summary(out, msg)
                    assert not msg.errors and not msg.warnings, (dtype, msg.errors, msg.warnings)
                    dx = mean_dx(out)
                    tolerance = tolerance_of.get(np.dtype(dtype).itemsize, 0.004)
                    assert abs(dx - SPEED * 0.2) < tolerance, (method, dtype, dx)
                    results['%d %s' % (method, np.dtype(dtype).name)] = round(dx, 4)
            return dict(s, mean_dx=results)
        self.run_case(case)

    def test_grid_too_small(self):
        def case():
            src = ball_source(dims=(5, 32, 32), spacing=(0.5, 2 / 31, 2 / 31))
            return rejected(src, sphere_mesh(), ['at least 6 points'])
        self.run_case(case)

    def test_flat_image(self):
        def case():
            src = ball_source(dims=(32, 32, 1), spacing=(2 / 31, 2 / 31, 1.0), origin=(-1, -1, 0))
            return rejected(src, words=['at least 6 points'])
        self.run_case(case)

    def test_oriented_image(self):
        def case():
            m = vtkMatrix3x3()
            m.SetElement(0, 0, 0.0)
            m.SetElement(0, 1, -1.0)
            m.SetElement(1, 0, 1.0)
            m.SetElement(1, 1, 0.0)
            src = ImageEditSource(ball(), TIMES, lambda img, t: img.SetDirectionMatrix(m))
            return rejected(src, sphere_mesh(), ['oriented images'])
        self.run_case(case)

    def test_zero_and_negative_spacing(self):
        def case():
            for spacing in ((0.0, 2 / 31, 2 / 31), (-2 / 31, 2 / 31, 2 / 31)):
                src = ball_source(spacing=spacing, origin=(1, -1, -1) if spacing[0] < 0 else
                                  (-1, -1, -1))
                result = rejected(src, sphere_mesh(), ['positive spacing'])
            return result
        self.run_case(case)


# ------------------------------------------------------------------------------------------------
class NonFiniteFieldTest(Case):
    def region(self, value, first_frame, given_mesh):
        def case():
            def f(x, y, z, t):
                v = ball()(x, y, z, t)
                if t > 0.05 or first_frame:
                    v = np.where((x > 0.1) & (y > 0.1), value, v)
                return v
            mesh = sphere_mesh() if given_mesh else None
            tracker, msg = new_tracker(ball_source(func=f), mesh)
            out = run(tracker)
            assert has(msg.warnings, 'non-finite field values', 'DEGENERATE'), msg.warnings
            if first_frame and not given_mesh and np.isnan(value):
                # (-inf gives finite contour points, on the region's boundary.)
                assert has(msg.warnings, 'crosses non-finite field values'), msg.warnings
            s = summary(out, msg, mesh)
            assert s['status'].get(2, 0) > 0, s['status']
            assert s['status'].get(0, 0) + s['status'].get(3, 0) > 0, s['status']
            X = points_of(out)
            near = (X[:, 0] > 0.1 - 0.2) & (X[:, 1] > 0.1 - 0.2)
            assert mean_dx(out, ~near) > 0.5 * SPEED * 0.2, mean_dx(out, ~near)
            return s
        return case

    def test_nan_region_later_frame(self):
        self.run_case(self.region(np.nan, False, True))

    def test_nan_region_first_frame_contour(self):
        self.run_case(self.region(np.nan, True, False))

    def test_nan_region_first_frame_given_mesh(self):
        self.run_case(self.region(np.nan, True, True))

    def test_plus_inf_region(self):
        self.run_case(self.region(np.inf, False, True))

    def test_minus_inf_region(self):
        self.run_case(self.region(-np.inf, True, False))

    def test_all_nan_frame(self):
        def case():
            def f(x, y, z, t):
                v = ball()(x, y, z, t)
                return np.full_like(v, np.nan) if abs(t - 0.1) < 1e-9 else v
            mesh = sphere_mesh()
            for method in range(4):
                tracker, msg = new_tracker(ball_source(func=f), mesh,
                                           VelocityMethod=method)
                out = run(tracker, 0.1)
                s = summary(out, msg, mesh)
                assert s['status'] == {2: mesh.GetNumberOfPoints()}, (method, s['status'])
                assert has(msg.warnings, 'non-finite field values'), msg.warnings
                # ... and the next, finite frame is tracked again from there.
                out = run(tracker, 0.2)
                summary(out, msg, mesh)
            return s
        self.run_case(case)


# ------------------------------------------------------------------------------------------------
class GridChangeTest(Case):
    def changed(self, dims=(32, 32, 32), origin=(-1, -1, -1), spacing=(2 / 31,) * 3):
        def case():
            base = ((32, 32, 32), (-1, -1, -1), (2 / 31,) * 3)

            def geometry(t):
                return base if t < 0.15 else (dims, origin, spacing)
            src = ball_source(times=[0, 0.1, 0.2, 0.3], geometry=geometry)
            mesh = sphere_mesh()
            tracker, msg = new_tracker(src, mesh)
            out = run(tracker, 0.3)
            assert has(msg.errors, 'different from the previous frame', 'stops at time 0.1'), \
                msg.errors
            s = summary(out, msg, mesh)
            assert abs(s['tracked_time'] - 0.1) < 1e-12, s['tracked_time']
            assert abs(mean_dx(out) - SPEED * 0.1) < 0.005, mean_dx(out)
            return s
        return case

    def test_different_origin(self):
        self.run_case(self.changed(origin=(-1.01, -1, -1)))

    def test_different_spacing(self):
        self.run_case(self.changed(spacing=(2 / 31, 2 / 31, 2.1 / 31)))

    def test_different_dimensions(self):
        self.run_case(self.changed(dims=(32, 33, 32)))


# ------------------------------------------------------------------------------------------------
class TimeTest(Case):
    def test_single_time_step_and_no_time_steps(self):
        def case():
            for times in ([0.0], []):
                mesh = sphere_mesh()
                # (Without TIME_STEPS the source is asked for the requested time: keep it static.)
                static = ball_source(times=times, func=lambda x, y, z, t: ball()(x, y, z, 0.0))
                tracker, msg = new_tracker(static, mesh)
                out = run(tracker, 1.0)
                assert has(msg.warnings, 'single time step'), msg.warnings
                s = summary(out, msg, mesh)
                d = np.abs(vtk_to_numpy(out.GetPointData().GetArray('SurfaceDistance')))
                assert d.max() < 1e-6, d.max()
            return s
        self.run_case(case)

    def test_non_uniform_times(self):
        def case():
            times = [0.0, 0.003, 0.05, 0.06, 0.2, 0.21, 0.5]
            out, msg, mesh = track_ball(0.5, times)
            s = summary(out, msg, mesh)
            assert not msg.errors and not msg.warnings, (msg.errors, msg.warnings)
            assert abs(s['tracked_time'] - 0.5) < 1e-12
            assert abs(mean_dx(out) - SPEED * 0.5) < 0.005, mean_dx(out)
            return s
        self.run_case(case)

    def test_decreasing_times(self):
        def case():
            out, msg, mesh = track_ball(0.2, [0, 0.1, 0.05, 0.2])
            assert has(msg.errors, 'time steps must increase', 'stops at time 0.1'), msg.errors
            s = summary(out, msg, mesh)
            assert abs(s['tracked_time'] - 0.1) < 1e-12, s['tracked_time']
            return s
        self.run_case(case)

    def test_repeated_time(self):
        def case():
            out, msg, mesh = track_ball(0.2, [0, 0.1, 0.1, 0.2])
            assert has(msg.errors, 'time steps must increase'), msg.errors
            return summary(out, msg, mesh)
        self.run_case(case)

    def test_requested_time_outside_the_range(self):
        def case():
            mesh = sphere_mesh()
            tracker, msg = new_tracker(ball_source(), mesh)
            for t in (-5.0, float('nan'), 1e300, float('inf')):
                out = run(tracker, t)
                s = summary(out, msg, mesh)
                assert s['tracked_time'] == (0.0 if not t > 1 else 0.2), (t, s['tracked_time'])
            assert not msg.errors, msg.errors
            return s
        self.run_case(case)

    def test_start_time_after_the_last_step(self):
        def case():
            out, msg, mesh = track_ball(10.0, StartTime=7.0)
            s = summary(out, msg, mesh)
            assert s['tracked_time'] == 0.2
            return s
        self.run_case(case)


# ------------------------------------------------------------------------------------------------
class MeshTest(Case):
    def test_empty_mesh(self):
        def case():
            return emptied(labelled(vtkPolyData()), ['surface input is empty'])
        self.run_case(case)

    def test_points_without_cells(self):
        def case():
            mesh = sphere_mesh()
            mesh.SetPolys(vtkCellArray())
            mesh.GetCellData().Initialize()
            return emptied(mesh, ['surface input is empty'])
        self.run_case(case)

    def test_only_vertices_and_lines(self):
        def case():
            X, _ = sphere_arrays(sphere_mesh())
            poly = vtkPolyData()
            poly.SetPoints(sphere_mesh().GetPoints())
            verts, lines = vtkCellArray(), vtkCellArray()
            for i in range(len(X)):
                verts.InsertNextCell(1, [i])
            for i in range(len(X) - 1):
                lines.InsertNextCell(2, [i, i + 1])
            poly.SetVerts(verts)
            poly.SetLines(lines)
            # No polygons given: nothing is said to be triangulated.
            return emptied(labelled(poly), ['vertex or line cells', 'no triangles'],
                           ['triangulated'])
        self.run_case(case)

    def test_mixed_cells_verts_lines_polygons_strips(self):
        def case():
            strip = vtkStripper()
            strip.SetInputData(sphere_mesh())
            strip.Update()
            mesh = vtkPolyData()
            mesh.DeepCopy(strip.GetOutput())
            n = mesh.GetNumberOfPoints()
            verts, lines, polys = vtkCellArray(), vtkCellArray(), vtkCellArray()
            verts.InsertNextCell(1, [0])
            lines.InsertNextCell(3, [1, 2, 3])
            # A quad and a pentagon across existing points (they overlap the strips; that is
            # allowed) and a triangle.
            polys.InsertNextCell(4, [20, 21, 37, 36])
            polys.InsertNextCell(5, [50, 51, 52, 68, 67])
            polys.InsertNextCell(3, [80, 81, 96])
            mesh.SetVerts(verts)
            mesh.SetLines(lines)
            mesh.SetPolys(polys)
            mesh = labelled(mesh)
            assert mesh.GetNumberOfStrips() > 0 and n == mesh.GetNumberOfPoints()
            out, msg, _ = track_ball(mesh=mesh)
            assert has(msg.warnings, 'vertex or line cells'), msg.warnings
            assert has(msg.warnings, 'triangulated'), msg.warnings
            s = summary(out, msg, mesh)
            assert out.GetNumberOfVerts() == 0 and out.GetNumberOfLines() == 0
            assert out.GetNumberOfStrips() == 0
            assert abs(mean_dx(out) - SPEED * 0.2) < 0.005, mean_dx(out)
            return s
        self.run_case(case)

    def test_polygons_cube(self):
        def case():
            cube = vtkCubeSource()
            cube.SetCenter(-0.2, 0, 0)
            cube.SetXLength(0.9)
            cube.SetYLength(0.9)
            cube.SetZLength(0.9)
            cube.Update()
            mesh = labelled(cube.GetOutput())
            out, msg, _ = track_ball(mesh=mesh)
            assert has(msg.warnings, 'triangulated'), msg.warnings
            s = summary(out, msg, mesh)
            assert out.GetNumberOfCells() == 12
            return s
        self.run_case(case)

    def test_duplicate_points_triangle_soup(self):
        def case():
            X, tris = sphere_arrays(sphere_mesh())
            soup = np.array([X[i] for t in tris for i in t])
            mesh = mesh_from(soup, [[3 * k, 3 * k + 1, 3 * k + 2] for k in range(len(tris))])
            out, msg, _ = track_ball(mesh=mesh)
            s = summary(out, msg, mesh)
            assert abs(mean_dx(out) - SPEED * 0.2) < 0.005, mean_dx(out)
            # Copies of one point move alike (the same field, the same velocity).
            Y = points_of(out)
            first = {}
            spread = 0.0
            for k, x in enumerate(map(tuple, soup)):
                spread = max(spread, np.abs(Y[k] - Y[first.setdefault(x, k)]).max())
            return dict(s, copies_spread=float(spread))
        self.run_case(case)

    def test_unused_points(self):
        def case():
            X, tris = sphere_arrays(sphere_mesh())
            rng = np.random.default_rng(3)
            extra = np.vstack([rng.uniform(-0.9, 0.9, (20, 3)),      # inside the grid
                               [[5.0, 5.0, 5.0], [0.95, 0.0, 0.0]],  # outside, near the edge
                               [[np.nan, 0.0, 0.0], [0.0, np.inf, 0.0]]])
            mesh = mesh_from(np.vstack([X, extra]), tris)
            out, msg, _ = track_ball(mesh=mesh)
            s = summary(out, msg, mesh)
            assert out.GetNumberOfPoints() == len(X) + len(extra)
            assert has(msg.warnings, 'non-finite coordinates'), msg.warnings
            used = np.arange(len(X))
            assert abs(mean_dx(out, used) - SPEED * 0.2) < 0.005, mean_dx(out, used)
            return s
        self.run_case(case)

    def test_non_manifold_edges(self):
        def case():
            X, tris = sphere_arrays(sphere_mesh())
            # Three fins on one edge, and a bow-tie vertex (two cones meeting at one point).
            a, b = tris[40][0], tris[40][1]
            mid = 0.5 * (X[a] + X[b])
            fins = [mid + 0.05 * np.array(d) for d in ((0, 0, 1), (0, 1, 0), (1, 0, 0))]
            Xn = np.vstack([X, fins])
            extra = [[a, b, len(X) + k] for k in range(3)]
            c = tris[100][0]
            extra += [[c, len(X), len(X) + 1], [c, len(X) + 2, len(X)]]
            mesh = mesh_from(Xn, tris + extra)
            out, msg, _ = track_ball(mesh=mesh)
            s = summary(out, msg, mesh)
            assert abs(mean_dx(out) - SPEED * 0.2) < 0.01, mean_dx(out)
            return s
        self.run_case(case)

    def test_mesh_far_off_the_surface(self):
        def case():
            results = {}
            for name, center, radius in (('inside', (-0.2, 0, 0), 0.05),
                                         ('outside', (-0.2, 0, 0), 0.78)):
                mesh = sphere_mesh(center, radius)
                out, msg, _ = track_ball(mesh=mesh)
                s = summary(out, msg, mesh)
                r = np.linalg.norm(points_of(out) - [-0.2 + SPEED * 0.2, 0, 0], axis=1)
                # Status 0, or 3 with rigid completion (the default): on a sphere the rows of a
                # vertex see only the normal; the neighbourhood fit completes the rest.
                status = vtk_to_numpy(out.GetPointData().GetArray('Status'))
                ok = (status == 0) | (status == 3)
                results[name] = (s['status'], float(np.abs(r[ok] - 0.5744).max()))
                assert ok.all(), s
                assert np.abs(r[ok] - 0.5744).max() < 1e-3, results
            return dict(s, results=results)
        self.run_case(case)

    def test_mesh_outside_the_grid(self):
        def case():
            mesh = sphere_mesh((3.0, 0, 0), 0.6)
            out, msg, _ = track_ball(mesh=mesh)
            s = summary(out, msg, mesh)
            n = mesh.GetNumberOfPoints()
            assert s['status'] == {1: n}, s['status']
            np.testing.assert_array_equal(points_of(out), points_of(mesh))
            # Issue 11, item 7: how many are outside, and no distance where none is computed.
            assert has(msg.warnings, '%d of the %d vertices' % (n, n), 'outside the field'), \
                msg.warnings
            d = vtk_to_numpy(out.GetPointData().GetArray('SurfaceDistance'))
            assert np.isnan(d).all(), d[:5]
            return s
        self.run_case(case)

    def test_mesh_partly_outside_the_grid(self):
        def case():
            mesh = sphere_mesh((0.6, 0, 0), 0.6)
            tracker, msg = new_tracker(ball_source(func=ball(lambda t: 0.6 + 0.0 * t)), mesh)
            out = run(tracker)
            s = summary(out, msg, mesh)
            status = vtk_to_numpy(out.GetPointData().GetArray('Status'))
            assert 1 in s['status'], s['status']
            np.testing.assert_array_equal(points_of(out)[status == 1],
                                          points_of(mesh)[status == 1])
            outside = int((status == 1).sum())
            assert has(msg.warnings, '%d of the %d vertices' % (outside, len(status)),
                       'outside the field'), msg.warnings
            d = vtk_to_numpy(out.GetPointData().GetArray('SurfaceDistance'))
            np.testing.assert_array_equal(np.isnan(d), status == 1)
            return s
        self.run_case(case)

    def test_vertices_leave_the_grid_during_tracking(self):
        def case():
            times = [0.05 * k for k in range(25)]
            mesh = sphere_mesh()
            results = {}
            for method in range(4):
                src = ball_source(times=times, func=ball(lambda t: -0.2 + 1.5 * t))
                tracker, msg = new_tracker(src, mesh, VelocityMethod=method)
                out = run(tracker, times[-1])
                s = summary(out, msg, mesh)
                results[method] = s['status']
                # The vertices stay in the grid's box (their moves stop on its faces); once the
                # ball has left, there is no surface: they stop (Status 2), none OUTSIDE_GRID.
                assert s['status'].get(1, 0) == 0 and s['status'].get(2, 0) > 0, \
                    (method, s['status'])
                x = points_of(out)
                assert (x >= -1.0 - 1e-9).all() and (x <= 1.0 + 1e-9).all(), method
            return dict(s, by_method=results)
        self.run_case(case)

    def constant_field(self, iso):
        def case():
            src = ball_source(func=lambda x, y, z, t: np.full_like(x, 0.25))
            tracker, msg = new_tracker(src, IsoValue=iso)
            out = run(tracker)
            assert has(msg.warnings, 'no surface at the iso value'), msg.warnings
            summary(out, msg, empty_ok=True)
            mesh = sphere_mesh()
            for method in range(4):
                tracker, msg = new_tracker(src, mesh, IsoValue=iso, VelocityMethod=method)
                out = run(tracker)
                s = summary(out, msg, mesh)
                assert s['status'] == {2: mesh.GetNumberOfPoints()}, (iso, method, s['status'])
                np.testing.assert_array_equal(points_of(out), points_of(mesh))
                # No gradient, no distance (issue 11, item 7: it was 0).
                d = vtk_to_numpy(out.GetPointData().GetArray('SurfaceDistance'))
                assert np.isnan(d).all(), (iso, method, d[:5])
            return s
        return case

    def test_constant_field(self):
        self.run_case(self.constant_field(0.0))

    # Issue 11, item 7: (f - iso) / |grad f| at a round-off gradient (the flat region of a field
    # of compact support) was reported as a distance of about 1e13 on stopped vertices.
    def test_round_off_gradient_has_no_distance(self):
        def case():
            src = ball_source(func=lambda x, y, z, t: 0.25 + 1e-14 * x)
            mesh = sphere_mesh()
            tracker, msg = new_tracker(src, mesh)
            out = run(tracker)
            s = summary(out, msg, mesh)
            assert s['status'] == {2: mesh.GetNumberOfPoints()}, s['status']
            d = vtk_to_numpy(out.GetPointData().GetArray('SurfaceDistance'))
            assert np.isnan(d).all(), d[:5]
            return s
        self.run_case(case)

    # Bug 4 of docs/ROBUSTNESS.md, fixed: on a field equal to the iso value everywhere, Newton
    # walked in a round-off direction out of the grid and every vertex got Status 1.
    def test_constant_field_equal_to_the_iso_value(self):
        self.run_case(self.constant_field(0.25))

    # Bug 5 of docs/ROBUSTNESS.md, fixed: at the edge of the ball's support the gradient is tiny
    # but not round-off; the huge velocity flagged vertices inside the grid OUTSIDE_GRID or
    # made one jump 6.5 cells in a step.
    def test_mesh_in_the_constant_region_of_a_metaball(self):
        def case():
            mesh = sphere_mesh((0.75, 0.75, 0.6), 0.1)
            results = {}
            for method in range(4):
                out, msg, _ = track_ball(mesh=mesh, VelocityMethod=method)
                s = summary(out, msg, mesh)
                results[method] = s['status']
                assert s['status'] == {2: mesh.GetNumberOfPoints()}, (method, s['status'])
                np.testing.assert_array_equal(points_of(out), points_of(mesh))
            return s
        self.run_case(case)

    def test_mesh_straddling_the_support_of_a_metaball(self):
        # Half in the ball's support, half in its constant -T region.
        def case():
            mesh = sphere_mesh((0.4, 0, 0), 0.6)
            results = {}
            for method in range(4):
                out, msg, _ = track_ball(mesh=mesh, VelocityMethod=method)
                results[method] = summary(out, msg, mesh)['status']
            return dict(summary(out, msg, mesh), by_method=results)
        self.run_case(case)

    def test_degenerate_triangles(self):
        def case():
            X, tris = sphere_arrays(sphere_mesh())
            a, b = tris[30][0], tris[30][1]
            Xn = np.vstack([X, 0.5 * (X[a] + X[b]), X[a]])
            m, c = len(X), len(X) + 1  # a point on edge ab; a copy of a
            extra = [[a, b, m],        # collinear: zero area
                     [a, a, b],        # a repeated id
                     [a, a, a],        # one point
                     [a, c, b]]        # two coincident points
            mesh = mesh_from(Xn, tris + extra)
            results = {}
            for method in range(4):
                out, msg, _ = track_ball(mesh=mesh, VelocityMethod=method)
                s = summary(out, msg, mesh)
                results[method] = s['status']
                assert abs(mean_dx(out) - expected_dx(method)) < 0.005, (method, mean_dx(out))
            return dict(s, by_method=results)
        self.run_case(case)

    def test_all_points_at_one_place(self):
        def case():
            X = np.tile([[-0.2 + 0.5744, 0.0, 0.0]], (10, 1))
            mesh = mesh_from(X, [[0, 1, 2], [2, 3, 4], [5, 6, 7], [7, 8, 9], [9, 0, 5]])
            for method in range(4):
                out, msg, _ = track_ball(mesh=mesh, VelocityMethod=method)
                s = summary(out, msg, mesh)
            return s
        self.run_case(case)

    # Bug 3 of docs/ROBUSTNESS.md, fixed: point ids out of range were not checked (out-of-bounds
    # reads and writes in BuildRings); such triangles are now dropped with a warning.
    def test_cell_ids_out_of_range(self):
        # An invalid polydata: a triangle refers to point ids that do not exist.
        def case():
            X, tris = sphere_arrays(sphere_mesh())
            results = {}
            for bad in ([0, 1, len(X)], [0, 1, len(X) + 100000], [0, 1, -1]):
                mesh = mesh_from(X, tris + [bad])
                out, msg, _ = track_ball(mesh=mesh)
                s = summary(out, msg, mesh, empty_ok=True)
                # The triangle is dropped with a warning; the rest is tracked.
                assert any('do not exist' in m for m in msg.warnings + msg.errors), \
                    (bad, 'invalid point ids accepted silently')
                results[str(bad)] = s['errors']
            return dict(s, by_ids=results)
        self.run_case(case)


# ------------------------------------------------------------------------------------------------
class ParameterTest(Case):
    def small_mesh(self):
        return sphere_mesh(resolution=6)  # 26 points

    def test_fairing_iterations_zero_and_ten_thousand(self):
        def case():
            mesh = self.small_mesh()
            seconds = {}
            for iterations in (0, 10000):
                tracker, msg = new_tracker(ball_source(), mesh,
                                           FairingIterations=iterations)
                start = time.monotonic()
                out = run(tracker)
                seconds[iterations] = round(time.monotonic() - start, 3)
                s = summary(out, msg, mesh)
                fd = vtk_to_numpy(out.GetPointData().GetArray('FairingDisplacement'))
                assert (fd == 0).all() if iterations == 0 else fd.max() > 0
                # The ball's centre, from a least-squares sphere through the vertices: with
                # 10000 passes the 26 vertices slide far along the sphere (its spring equilibrium
                # is not unique), so their mean displacement is not the ball's (measured 0.083
                # with curvature invariance, 0.046 with rigid completion); the sphere they sit on
                # is.
                P = points_of(out)
                A = np.column_stack([2.0 * P, np.ones(len(P))])
                centre = np.linalg.lstsq(A, (P * P).sum(1), rcond=None)[0][:3]
                assert np.abs(centre - [-0.2 + SPEED * 0.2, 0, 0]).max() < 1e-3, (iterations,
                                                                                  centre)
                if iterations == 0:
                    assert abs(mean_dx(out) - SPEED * 0.2) < 0.01, (iterations, mean_dx(out))
                d = np.abs(vtk_to_numpy(out.GetPointData().GetArray('SurfaceDistance')))
                assert d.max() < 1e-6, d.max()
            return dict(s, seconds=seconds)
        self.run_case(case)

    def test_negative_weights_are_clamped(self):
        def case():
            mesh = sphere_mesh()
            tracker, msg = new_tracker(ball_source(), mesh, LevelSetWeight=-1.0,
                                       TotalVelocityWeight=-2.0, CurvatureWeight=-3.0)
            assert (tracker.GetLevelSetWeight(), tracker.GetTotalVelocityWeight(),
                    tracker.GetCurvatureWeight()) == (0.0, 0.0, 0.0)
            results = {}
            for method in range(4):
                tracker.SetVelocityMethod(method)
                out = run(tracker)
                results[method] = summary(out, msg, mesh)['status']
            # Only the level-set row negative: the rest still determine the motion.
            out, msg, _ = track_ball(mesh=mesh, LevelSetWeight=-1.0)
            s = summary(out, msg, mesh)
            return dict(s, all_zero_by_method=results)
        self.run_case(case)

    def test_huge_weights(self):
        def case():
            mesh = sphere_mesh()
            results = {}
            for method in range(4):
                tracker, msg = new_tracker(ball_source(), mesh,
                                           LevelSetWeight=1e300, TotalVelocityWeight=1e300,
                                           CurvatureWeight=float('inf'), VelocityMethod=method)
                out = run(tracker)
                results[method] = summary(out, msg, mesh)['status']
            return dict(summary(out, msg, mesh), by_method=results)
        self.run_case(case)

    def test_non_finite_parameters(self):
        # NaN passes vtkSetClampMacro unchanged: each parameter in turn, every method.
        names = ['LevelSetWeight', 'TotalVelocityWeight', 'CurvatureWeight',
                 'SingularValueThreshold', 'FairingStiffness', 'NeighbourhoodRadius',
                 'CompletionThreshold', 'RigidDamping']

        def case():
            mesh = sphere_mesh(resolution=10)
            results = {}
            for name in names:
                for method in range(4):
                    tracker, msg = new_tracker(ball_source(), mesh,
                                               VelocityMethod=method, **{name: float('nan')})
                    out = run(tracker)
                    s = summary(out, msg, mesh, empty_ok=True)
                    results['%s/%d' % (name, method)] = s['status']
            return dict(s, by_parameter=results)
        self.run_case(case)

    # Bug 6 of docs/ROBUSTNESS.md, fixed: a non-finite IsoValue was accepted silently (NaN/Inf
    # SurfaceDistance); now an error.
    def test_non_finite_iso_value(self):
        def case():
            mesh = sphere_mesh(resolution=10)
            for iso in (float('nan'), float('inf'), -float('inf')):
                out, msg, _ = track_ball(mesh=mesh, IsoValue=iso)
                s = summary(out, msg, mesh, empty_ok=True)
                assert msg.errors, (iso, 'no message')
            return s
        self.run_case(case)

    def test_iso_value_outside_the_field_range(self):
        # The field is in [-0.3, 0.7].
        def case():
            results = {}
            for iso in (5.0, -1.0):
                tracker, msg = new_tracker(ball_source(), IsoValue=iso)
                out = run(tracker)
                assert has(msg.warnings, 'no surface at the iso value'), msg.warnings
                summary(out, msg, empty_ok=True)
                mesh = sphere_mesh()
                for method in range(4):
                    out, msg, _ = track_ball(mesh=mesh, IsoValue=iso, VelocityMethod=method)
                    s = summary(out, msg, mesh)
                    results['%g/%d' % (iso, method)] = s['status']
            return dict(s, by_iso=results)
        self.run_case(case)

    # Bug 7 of docs/ROBUSTNESS.md, fixed: with IsoValue above the field's maximum, vertices
    # collapsed near the maximum and were reported tracked, with no message.
    def test_iso_value_above_the_field_maximum(self):
        def case():
            out, msg, mesh = track_ball(IsoValue=5.0)
            s = summary(out, msg, mesh)
            status = vtk_to_numpy(out.GetPointData().GetArray('Status'))
            d = np.abs(vtk_to_numpy(out.GetPointData().GetArray('SurfaceDistance')))
            assert msg.warnings, 'no message'
            assert not ((status != 1) & (status != 2) & (d > 2 / 31)).any(), \
                'vertices far off any surface reported as tracked'
            return s
        self.run_case(case)

    # Bug 5 of docs/ROBUSTNESS.md (the constant-region case's root), fixed: the undamped
    # solve (CompletionThreshold 0, NeighbourhoodRadius 1e3) flagged vertices inside the grid
    # OUTSIDE_GRID.
    def test_wild_velocity_is_not_outside_the_grid(self):
        def case():
            mesh = sphere_mesh()
            for name, value in (('CompletionThreshold', 0.0), ('NeighbourhoodRadius', 1e3)):
                out, msg, _ = track_ball(mesh=mesh, VelocityMethod=3, **{name: value})
                s = summary(out, msg, mesh)
                assert 1 not in s['status'], (name, s['status'])
            return s
        self.run_case(case)

    def test_all_velocity_methods(self):
        def case():
            mesh = sphere_mesh()
            dx = {}
            for method in range(5):
                tracker, msg = new_tracker(ball_source(), mesh,
                                           VelocityMethod=method)
                out = run(tracker)
                s = summary(out, msg, mesh)
                dx[method] = round(mean_dx(out), 5)
                assert abs(dx[method] - expected_dx(method)) < 0.005, dx
                assert not msg.errors and not msg.warnings
            tracker = vtkSurfaceTracker()
            tracker.SetVelocityMethod(-1)
            assert tracker.GetVelocityMethod() == 0
            tracker.SetVelocityMethod(5)
            assert tracker.GetVelocityMethod() == 4
            return dict(s, mean_dx=dx)
        self.run_case(case)

    def test_extreme_solver_settings(self):
        settings = [('SingularValueThreshold', 0.0), ('SingularValueThreshold', 1.0),
                    ('FairingStiffness', 0.0), ('FairingStiffness', 1.0),
                    ('ProjectionIterations', 1), ('ProjectionIterations', 1000),
                    ('NeighbourhoodRadius', 1e-3), ('NeighbourhoodRadius', 1e3),
                    ('CompletionThreshold', 0.0), ('CompletionThreshold', 1e3),
                    ('RigidDamping', 0.0), ('RigidDamping', 1.0), ('AdaptiveStiffness', True),
                    ('CurvatureFormula', 1)]

        def case():
            mesh = sphere_mesh()
            results = {}
            for name, value in settings:
                for method in range(4):
                    tracker, msg = new_tracker(ball_source(), mesh,
                                               VelocityMethod=method, **{name: value})
                    out = run(tracker)
                    s = summary(out, msg, mesh)
                    results['%s=%g/%d' % (name, value, method)] = round(mean_dx(out), 4)
            for value in (1, 100):  # band flow's Gauss-Newton iterations, at both ends
                tracker, msg = new_tracker(ball_source(), mesh, VelocityMethod=4,
                                           BandFlowIterations=value)
                out = run(tracker)
                s = summary(out, msg, mesh)
                results['BandFlowIterations=%d/4' % value] = round(mean_dx(out), 4)
                want = expected_dx(4)
                assert abs(mean_dx(out) - want) < 0.1 * want, (value, mean_dx(out), want)
            return dict(s, mean_dx=results)
        self.run_case(case)


def print_table():
    runs = sum(s['checked'] for _, _, _, s in RESULTS if isinstance(s, dict))
    print('\n%d cases, %d tracker outputs checked (passing cases); %.1f s'
          % (len(RESULTS), runs, sum(r[2] for r in RESULTS)))
    print('case | outcome | seconds | points | status counts | messages')
    for name, outcome, seconds, s in RESULTS:
        if not isinstance(s, dict):
            print('%s | %s | %.2f | %s' % (name, outcome, seconds, s))
            continue
        msgs = ['E: ' + m for m in s.get('errors', [])[:1]] + \
            ['W: ' + m for m in s.get('warnings', [])[:2]]
        extra = {k: v for k, v in s.items()
                 if k not in ('errors', 'warnings', 'points', 'cells', 'status', 'tracked_time',
                              'non_finite_given', 'checked')}
        print('%s | %s | %.2f | %d | %s | %s | %s' % (name, outcome, seconds, s['points'],
                                                     s['status'], ' / '.join(msgs), extra))


if __name__ == '__main__':
    result = unittest.main(verbosity=2, exit=False).result
    print_table()
    sys.exit(0 if result.wasSuccessful() else 1)
