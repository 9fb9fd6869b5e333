"""Running tracking experiments: one run = one scene configuration + one method + tracker
parameters, tracked frame by frame and measured against the exact motion.

Errors are vertex distances to the exact position (scene.TransformPoints of the initial, i.e.
frame-0, positions), in % of the ball radius. Per frame: the mean and the max over the vertices.
Summaries: the mean over all frames (frames 1..N) and the value at the last whole revolution.

Runs are plain dicts (make_run); execute() deduplicates them (two experiments asking for the same
run share it), runs them in a process pool, and returns {key: result}.
"""
import argparse
import importlib
import json
import multiprocessing
import os
import sys
import time

import numpy as np

import scenes


def make_run(scene, method, cfg=None, quick=False, params=None, pvd=None, pvd_every=10,
             paint=False, threads=1, exclusive=False, **overrides):
    """A run. `cfg` a scene_config (else built from `scene`, `quick`, `overrides`); `params`
    tracker parameters on top of the filter's defaults (values equal to a default are dropped, so
    that equal runs have equal keys); `pvd` a folder to write the series to."""
    cfg = cfg or scenes.scene_config(scene, quick=quick, **overrides)
    sim = dict(scene=cfg['name'], grid=int(cfg['grid']), frames=int(cfg['frames']),
               revolutions=float(cfg['revolutions']), method=method,
               params=dict(sorted((k, v) for k, v in (params or {}).items()
                                  if scenes.TRACKER_DEFAULTS.get(k) != v)), paint=bool(paint),
               threads=int(threads))
    return dict(sim=sim, pvd=pvd, pvd_every=int(pvd_every), exclusive=bool(exclusive))


def key(run):
    return json.dumps(run['sim'], sort_keys=True)


def label(run):
    s = run['sim']
    p = ','.join('%s=%s' % kv for kv in s['params'].items())
    return '%s/%s grid %d, %d f/rev, %g rev%s%s' % (s['scene'], s['method'], s['grid'],
                                                    s['frames'], s['revolutions'],
                                                    ' [' + p + ']' if p else '',
                                                    ' painted' if s['paint'] else '')


# --- mesh measures --------------------------------------------------------------------------
def unique_edges(tris):
    e = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    e.sort(axis=1)
    return np.unique(e, axis=0)


def triangle_min_angles(pts, tris):
    """Smallest angle of each triangle, in degrees."""
    a, b, c = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]

    def angle(p, q, r):  # at p
        u, v = q - p, r - p
        cos = (u * v).sum(1) / np.maximum(np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1),
                                          1e-300)
        return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))
    return np.minimum(np.minimum(angle(a, b, c), angle(b, c, a)), angle(c, a, b))


def mesh_quality(pts, tris, edges):
    """(minimum triangle angle in degrees, 1st percentile of the triangles' minimum angles,
    edge-length spread = std/mean of the edge lengths)."""
    ang = triangle_min_angles(pts, tris)
    lengths = np.linalg.norm(pts[edges[:, 0]] - pts[edges[:, 1]], axis=1)
    return float(ang.min()), float(np.percentile(ang, 1)), float(lengths.std() / lengths.mean())


# --- painting (attribute advection) ---------------------------------------------------------
STRIPE_WIDTH = 0.25       # sigma
STRIPE_DIRECTION = np.array([np.cos(np.radians(20.0)), np.sin(np.radians(20.0)), 0.0])
CHECKER_CELLS = 8         # texture: 8 x 8 checker over the texture-coordinate unit square
TCOORD_SCALE = 0.25       # texture coordinates (u, v) = (x, y) * scale + 0.5: one checker tile
#                           repeat every 4 sigma, i.e. a 0.5 sigma checker square


def stripes(pts):
    return np.floor(pts @ STRIPE_DIRECTION / STRIPE_WIDTH).astype(np.int64) % 2


def tcoords(pts):
    return pts[:, :2] * TCOORD_SCALE + 0.5


def mesh_changed(mesh):
    """Whether the tracker changed the mesh since the start: a split, collapse, flip or topology
    event in the per-frame counts of its field data (as Examples/common/Tracking.cxx)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    fd = mesh.GetFieldData()
    for name in ('RemeshSplits', 'RemeshCollapses', 'RemeshFlips', 'TopologyEvents',
                 'TopologyFallbacks'):
        counts = fd.GetArray(name)
        if counts is not None and np.any(vtk_to_numpy(counts) != 0):
            return True
    return False


def contour(image, iso=0.0):
    """The Flying Edges triangles of image at iso (no normals, gradients or scalars; a copy)."""
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
    fe = vtkFlyingEdges3D()
    fe.SetInputData(image)
    fe.SetValue(0, iso)
    fe.ComputeNormalsOff()
    fe.ComputeGradientsOff()
    fe.ComputeScalarsOff()
    fe.Update()
    mesh = vtkPolyData()
    mesh.DeepCopy(fe.GetOutput())
    return mesh


def painted_contour(pipe):
    """The Flying Edges contour of frame 0 with point scalars 'Stripes' (0/1 stripes across the
    blobs) and texture coordinates 'TCoords' (a planar projection along z)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    pipe.field.UpdateTimeStep(pipe.times()[0])
    mesh = contour(pipe.field.GetOutput())
    pts = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    s = numpy_to_vtk(stripes(pts).astype(np.float64), deep=1)
    s.SetName('Stripes')
    mesh.GetPointData().SetScalars(s)
    tc = numpy_to_vtk(np.ascontiguousarray(tcoords(pts)), deep=1)
    tc.SetName('TCoords')
    mesh.GetPointData().SetTCoords(tc)
    return mesh


# --- one run ---------------------------------------------------------------------------------
def write_pvd(path, entries):
    with open(path, 'w') as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                '  <Collection>\n')
        for t, name in entries:
            f.write('    <DataSet timestep="%.17g" part="0" file="%s"/>\n' % (t, name))
        f.write('  </Collection>\n</VTKFile>\n')


def _write_frame(folder, k, t, out, err):
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk
    poly = vtkPolyData()
    poly.ShallowCopy(out)
    e = numpy_to_vtk(err, deep=1)
    e.SetName('Error')  # distance to the exact position, % of the ball radius
    poly.GetPointData().AddArray(e)
    name = 'tracked_%05d.vtp' % k
    w = vtkXMLPolyDataWriter()
    w.SetFileName(os.path.join(folder, name))
    w.SetInputData(poly)
    w.SetDataModeToBinary()  # inline binary: appended data cannot be read back here
    w.Write()
    return (t, name)


def run_one(run):
    """Track one run; returns a dict of numpy arrays and numbers (picklable)."""
    from vtkmodules.vtkCommonCore import vtkPoints, vtkSMPTools
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    sim = run['sim']
    if sim['threads'] > 1:
        vtkSMPTools.SetBackend('STDThread')
        vtkSMPTools.Initialize(sim['threads'])
    else:
        vtkSMPTools.SetBackend('Sequential')
    cfg = scenes.scene_config(sim['scene'], grid=sim['grid'], frames=sim['frames'],
                              revolutions=sim['revolutions'])
    pipe = scenes.Pipeline(cfg, sim['method'], sim['params'])
    if sim['paint']:
        pipe.tracker.SetSurfaceData(painted_contour(pipe))
    times = pipe.times()
    tracker = pipe.tracker
    sigma = scenes.BALL_RADIUS

    t_start = time.perf_counter()
    tracker.UpdateTimeStep(times[0])
    setup_s = time.perf_counter() - t_start
    out = tracker.GetOutput()
    p0 = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64).copy()
    tris = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).astype(np.int64).reshape(-1, 3)
    edges = unique_edges(tris)
    initial_tris = tris
    initial_arrays = point_arrays(out)
    init = vtkPoints()
    init.SetDataTypeToDouble()
    init.SetData(numpy_to_vtk(p0, deep=1))
    moved = vtkPoints()
    moved.SetDataTypeToDouble()

    n = len(times)
    mean_err, max_err = np.zeros(n), np.zeros(n)
    q_min, q_p1, q_spread = np.zeros(n), np.zeros(n), np.zeros(n)
    step_ms = np.zeros(n)
    q_min[0], q_p1[0], q_spread[0] = mesh_quality(p0, tris, edges)
    folder = run.get('pvd')
    entries = []
    if folder:
        os.makedirs(folder, exist_ok=True)
        entries.append(_write_frame(folder, 0, times[0], out, np.zeros(len(p0))))
    pts, err = p0, np.zeros(len(p0))
    for k in range(1, n):
        t0 = time.perf_counter()
        tracker.UpdateTimeStep(times[k])
        step_ms[k] = 1000.0 * (time.perf_counter() - t0)
        out = tracker.GetOutput()
        pts = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
        if mesh_changed(out):
            # The mesh changed (remeshing, topology change): each vertex's material start is its
            # position less Displacement (carried, interpolated on new vertices), and the
            # triangles are the frame's own.
            start = pts - vtk_to_numpy(out.GetPointData().GetArray('Displacement'))
            init.SetData(numpy_to_vtk(np.ascontiguousarray(start), deep=1))
            tris = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).astype(np.int64)
            tris = tris.reshape(-1, 3)
            edges = unique_edges(tris)
        scenes_t = times[k]
        pipe.source.TransformPoints(scenes_t, init, moved)
        exact = vtk_to_numpy(moved.GetData())
        err = 100.0 * np.linalg.norm(pts - exact, axis=1) / sigma
        mean_err[k], max_err[k] = err.mean(), err.max()
        q_min[k], q_p1[k], q_spread[k] = mesh_quality(pts, tris, edges)
        if folder and (k % run['pvd_every'] == 0 or k == n - 1):
            entries.append(_write_frame(folder, k, times[k], out, err))
    if folder:
        write_pvd(os.path.join(folder, 'tracked.pvd'), entries)
    status = vtk_to_numpy(out.GetPointData().GetArray('Status'))
    arrays = point_arrays(out)
    return dict(key=key(run), label=label(run), sim=sim, times=times, mean_err=mean_err,
                max_err=max_err, min_angle=q_min, min_angle_p1=q_p1, edge_spread=q_spread,
                step_ms=step_ms, setup_s=setup_s, n_vertices=len(p0), n_triangles=len(tris),
                dims=list(pipe.dims), spacing=pipe.spacing, bounds=list(pipe.bounds),
                initial=p0, initial_tris=initial_tris, initial_arrays=initial_arrays,
                final=pts.copy(), final_err=err.copy(), tris=tris,
                status=np.bincount(status.astype(np.int64), minlength=4).tolist(),
                arrays=arrays, length_scale=tracker.GetLengthScale(), pvd=folder)


def point_arrays(out):
    """The painted and per-vertex arrays of an output, copied (those it has)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    arrays = {}
    for name in ('Stripes', 'TCoords', 'Determinacy'):
        a = out.GetPointData().GetArray(name)
        if a is not None:
            arrays[name] = vtk_to_numpy(a).astype(np.float64).copy()
    return arrays


def _cost(run):
    if 'cost' in run:  # a run of another kind (e.g. fluid.py) states its own
        return run['cost']
    s = run['sim']
    g = s['grid'] if s['scene'] != 'orbit' else s['grid'] / 2.0
    fair = 1 + s['params'].get('FairingIterations', 10) / 10.0
    return s['frames'] * s['revolutions'] * g * g * fair


def _worker(run):
    t0 = time.time()
    if run.get('module'):  # a run of another kind: its module's run_one, its own headline
        r = importlib.import_module(run['module']).run_one(run)
        print('  done %-75s %6.1f s  %s' % (r['label'], time.time() - t0, r.get('headline', '')),
              flush=True)
        return r
    r = run_one(run)
    print('  done %-75s %6.1f s  mean %.3g%%' % (r['label'], time.time() - t0,
                                                 summary(r)['mean']), flush=True)
    return r


def execute(runs, jobs=1):
    """Run each distinct run once (a run with a pvd folder wins over one without); `jobs`
    processes. Exclusive runs (timing) run alone, in this process, after the others."""
    unique = {}
    for r in runs:
        k = key(r)
        if k not in unique:
            unique[k] = dict(r)
        else:  # merge: keep a pvd folder, and run alone if either asks for it
            u = unique[k]
            if r.get('pvd') and not u.get('pvd'):
                u['pvd'], u['pvd_every'] = r['pvd'], r['pvd_every']
            u['exclusive'] = u.get('exclusive') or r.get('exclusive')
    todo = sorted(unique.values(), key=_cost, reverse=True)
    alone = [r for r in todo if r.get('exclusive')]
    pooled = [r for r in todo if not r.get('exclusive')]
    print('%d runs (%d distinct), %d job(s)' % (len(runs), len(todo), jobs), flush=True)
    results = {}
    if jobs > 1 and len(pooled) > 1:
        ctx = multiprocessing.get_context('fork')
        with ctx.Pool(jobs, maxtasksperchild=4) as pool:
            for r in pool.imap_unordered(_worker, pooled):
                results[r['key']] = r
    else:
        for run in pooled:
            r = _worker(run)
            results[r['key']] = r
    for run in alone:
        r = _worker(run)
        results[r['key']] = r
    return results


def get(results, run):
    return results[key(run)]


def summarised(results, labelled_runs):
    """For each (label..., run) of an experiment's runs: (labels, result, summary(result))."""
    for *labels, run in labelled_runs:
        r = get(results, run)
        yield tuple(labels), r, summary(r)


def folder(args, name):
    """The experiment's output folder under --out, created."""
    path = os.path.join(args.out, name)
    os.makedirs(path, exist_ok=True)
    return path


# --- summaries -------------------------------------------------------------------------------
def whole_revolution_index(r, rev=None):
    """Index of the frame at whole revolution `rev` (default: the last whole revolution; the
    last frame for runs shorter than one revolution)."""
    frames = r['sim']['frames']
    n = len(r['times']) - 1
    k = (n // frames) * frames if rev is None else int(round(rev * frames))
    return min(k, n) if k > 0 else n  # shorter than a revolution: the last frame


def summary(r, rev=None):
    """mean / max over all frames (mean over frames of the per-frame mean / max vertex error),
    the same at the last whole revolution (or `rev`), and mesh quality, step time."""
    k = whole_revolution_index(r, rev)
    return dict(mean=float(r['mean_err'][1:].mean()) if len(r['times']) > 1 else 0.0,
                max=float(r['max_err'][1:].mean()) if len(r['times']) > 1 else 0.0,
                mean_rev=float(r['mean_err'][k]), max_rev=float(r['max_err'][k]),
                rev=r['times'][k], min_angle=float(r['min_angle'].min()),
                min_angle_end=float(r['min_angle'][-1]), spread_end=float(r['edge_spread'][-1]),
                spread_0=float(r['edge_spread'][0]), ms=float(r['step_ms'][1:].mean())
                if len(r['times']) > 1 else 0.0, vertices=r['n_vertices'])


# --- output helpers --------------------------------------------------------------------------
def write_csv(path, header, rows):
    with open(path, 'w') as f:
        f.write(','.join(header) + '\n')
        for row in rows:
            f.write(','.join(_fmt(v) for v in row) + '\n')


def _fmt(v):
    if isinstance(v, float):
        return '%.6g' % v
    return str(v)


def markdown_table(header, rows, fmt=None):
    fmt = fmt or {}
    lines = ['| ' + ' | '.join(header) + ' |', '|' + '---|' * len(header)]
    for row in rows:
        cells = []
        for h, v in zip(header, row):
            if isinstance(v, float):
                cells.append(fmt.get(h, '%.3g') % v)
            else:
                cells.append(str(v))
        lines.append('| ' + ' | '.join(cells) + ' |')
    return '\n'.join(lines)


def fmt_err(v):
    """An error in % sigma, to a sensible number of digits."""
    if v >= 10:
        return '%.1f' % v
    if v >= 1:
        return '%.2f' % v
    if v >= 0.01:
        return '%.3f' % v
    return '%.1e' % v


def parser(description, default_out):
    p = argparse.ArgumentParser(description=description,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--out', default=default_out, help='output folder (default %(default)s)')
    p.add_argument('--quick', action='store_true', help='tiny sizes (tests): numbers not meaningful')
    p.add_argument('--jobs', type=int, default=2, help='parallel runs (default %(default)s)')
    p.add_argument('--methods', default=','.join(scenes.METHOD_NAMES),
                   help='comma-separated subset of %s' % ','.join(scenes.METHOD_NAMES))
    p.add_argument('--grid', type=int, help='grid points along the longest side')
    p.add_argument('--frames', type=int, help='frames per revolution')
    p.add_argument('--revolutions', type=float, help='length of the run')
    p.add_argument('--no-render', action='store_true', help='no VTK renderings')
    return p


def methods(args):
    m = [s.strip() for s in args.methods.split(',') if s.strip()]
    for s in m:
        if s not in scenes.METHOD_ID:
            sys.exit('unknown method %r (choose from %s)' % (s, ','.join(scenes.METHOD_NAMES)))
    return m


def option(args, name, full, quick):
    """The option args.<name> when given, else its default: `full`, or with --quick the
    shorter `quick` (the quick run is a smoke test)."""
    value = getattr(args, name)
    if value is not None:
        return value
    return quick if args.quick else full


def floats(text):
    return [float(s) for s in text.split(',') if s.strip()]


def ints(text):
    return [int(s) for s in text.split(',') if s.strip()]


# --- standalone experiments ------------------------------------------------------------------
def standalone(module, argv=None):
    """Run one experiment module alone: parse its options, track, report (tables printed)."""
    args = module.build_parser().parse_args(argv)
    if not args.no_render:
        import render
        render.ensure_display()
    os.makedirs(args.out, exist_ok=True)
    print(scenes.describe(cfgs=module.scene_configs(args)), flush=True)
    results = execute(module.runs(args), jobs=args.jobs)
    rep = module.report(args, results)
    print('\n' + rep['markdown'])
    with open(os.path.join(args.out, module.NAME + '.md'), 'w') as f:
        f.write(rep['markdown'] + '\n')
    return rep
