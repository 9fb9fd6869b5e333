"""vtkSurfaceTracker on randomised inputs, for a bounded time: random metaball fields (1-4 balls,
random radii, weights, threshold, linear and rotational motion, noise, sometimes a NaN patch) on
random grids (8-28 points per axis, anisotropic spacing, random origin) in a random dtype, over
random time sequences (2-8 frames, non-uniform steps); random meshes (none: the contour; UV
spheres or cubes of random resolution, noisy, sometimes with a non-finite point, a degenerate
triangle or unused points) with random point and cell arrays; random parameters (all four
methods, weights, fairing, stiffness, thresholds, iso value); random request sequences (forward,
back, the same time again). Every output must satisfy the invariants of
robustness_utils.check_output; each iteration runs in a forked child (crash or hang: fails).

Environment: SURFACETRACKING_RANDOM_SEED (default: from the clock; printed), _SECONDS (time
budget, default 40), _ITERATION (replay one iteration of the seed only). Iteration k of seed S
draws from numpy's default_rng([S, k]), so a failure is replayed by seed and iteration alone.

Run: PYTHONPATH=<build>/lib/python3.11/site-packages /usr/bin/python3 TestRobustnessRandomised.py
"""
import os
import sys
import time
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from robustness_utils import (  # noqa: E402
    FunctionImageSource, check_output, new_tracker, run_isolated)

from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkTriangleFilter  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource  # noqa: E402
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402

ENV = 'SURFACETRACKING_RANDOM_'
SEED = int(os.environ.get(ENV + 'SEED', int(time.time() * 1000) % (2 ** 31)))
SECONDS = float(os.environ.get(ENV + 'SECONDS', 40))
ONLY = os.environ.get(ENV + 'ITERATION')
CASE_LIMIT = 30.0  # seconds per iteration (the largest draw takes about 2)


def random_field(rng):
    """A FunctionImageSource and a description of it."""
    nballs = int(rng.integers(1, 5))
    centres = rng.uniform(-0.5, 0.5, (nballs, 3))
    radii = rng.uniform(0.35, 1.0, nballs)
    weights = rng.uniform(0.5, 1.5, nballs)
    threshold = float(rng.uniform(0.15, 0.5))
    velocity = rng.normal(0, 0.3, 3)
    omega = float(rng.normal(0, 2.0))  # radians per unit time, about z
    noise = float(rng.choice([0.0, 0.0, 1e-6, 1e-3]))
    nan_patch = bool(rng.random() < 0.1)
    dims = tuple(int(d) for d in rng.integers(8, 29, 3))
    spacing = tuple(float(s) for s in rng.uniform(1.8, 2.6, 3) / (np.array(dims) - 1))
    origin = tuple(float(o) for o in rng.uniform(-1.3, -0.9, 3))
    dtype = rng.choice(['float64', 'float64', 'float32', 'int32', 'int16'])
    scale = {'float64': 1.0, 'float32': 1.0, 'int32': 1e7, 'int16': 2e4}[dtype]
    nframes = int(rng.integers(2, 9))
    steps = rng.uniform(0.005, 0.08, nframes - 1)
    times = [0.0] + list(np.cumsum(steps))
    noise_seed = int(rng.integers(1 << 30))

    def f(x, y, z, t):
        c, s = np.cos(omega * t), np.sin(omega * t)
        v = np.full_like(x, -threshold)
        for k in range(nballs):
            p = centres[k] + velocity * t
            px, py = c * p[0] - s * p[1], s * p[0] + c * p[1]
            r2 = ((x - px) ** 2 + (y - py) ** 2 + (z - p[2]) ** 2) / radii[k] ** 2
            v += weights[k] * np.where(r2 < 1.0, (1.0 - r2) ** 3, 0.0)
        if noise:
            v += noise * np.random.default_rng([noise_seed, int(t * 1e6)]).standard_normal(v.shape)
        if nan_patch and t > 0:
            v = np.where((x > 0.2) & (y > 0.2) & (z > 0.2), np.nan, v)
        if scale == 1.0:
            return v
        info = np.iinfo(dtype)  # integers: no NaN, clipped to the type's range
        return np.clip(np.nan_to_num(scale * v, nan=0.0), info.min, info.max)
    source = FunctionImageSource(f, times, dims=dims, origin=origin, spacing=spacing,
                                 dtype=np.dtype(dtype).type)
    described = dict(balls=nballs, threshold=round(threshold, 3), dims=dims, dtype=dtype,
                     frames=nframes, noise=noise, nan_patch=nan_patch)
    return source, times, scale, described


def random_arrays(rng, poly):
    """One or two random point arrays and one or two random cell arrays."""
    for data, n, prefix in ((poly.GetPointData(), poly.GetNumberOfPoints(), 'P'),
                            (poly.GetCellData(), poly.GetNumberOfCells(), 'C')):
        for k in range(int(rng.integers(1, 3))):
            dtype = rng.choice(['float64', 'float32', 'int32', 'uint8'])
            comps = int(rng.integers(1, 5))
            values = rng.uniform(0, 200, (n, comps)).astype(dtype)
            a = numpy_to_vtk(values, deep=1)
            a.SetName('%s%d_%s_%d' % (prefix, k, dtype, comps))
            data.AddArray(a)


def random_mesh(rng):
    """None (contour the first frame) or a labelled random mesh, and a description."""
    kind = rng.choice(['none', 'sphere', 'sphere', 'cube'])
    if kind == 'none':
        return None, dict(mesh='contour')
    if kind == 'sphere':
        src = vtkSphereSource()
        src.SetThetaResolution(int(rng.integers(3, 25)))
        src.SetPhiResolution(int(rng.integers(3, 25)))
        src.SetRadius(float(rng.uniform(0.1, 1.0)))
    else:
        src = vtkCubeSource()
        for setter in (src.SetXLength, src.SetYLength, src.SetZLength):
            setter(float(rng.uniform(0.2, 1.5)))
    src.SetCenter(*rng.uniform(-0.5, 0.5, 3))
    src.Update()
    mesh = vtkPolyData()
    if kind == 'cube' and rng.random() < 0.5:
        tri = vtkTriangleFilter()
        tri.SetInputConnection(src.GetOutputPort())
        tri.Update()
        mesh.DeepCopy(tri.GetOutput())
    else:
        mesh.DeepCopy(src.GetOutput())
    X = vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)
    X = X + float(rng.choice([0.0, 0.01, 0.05])) * rng.standard_normal(X.shape)
    extras = []
    if rng.random() < 0.15:
        X[int(rng.integers(len(X)))] = [np.nan, 0.0, np.inf]
        extras.append('non-finite point')
    if rng.random() < 0.15:
        X = np.vstack([X, rng.uniform(-1.5, 1.5, (5, 3))])
        extras.append('unused points')
    pts = mesh.GetPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(X), deep=1))
    if rng.random() < 0.15 and mesh.GetNumberOfPolys() > 0:
        polys = mesh.GetPolys()
        polys.InsertNextCell(3, [0, 0, 1])
        extras.append('degenerate triangle')
    if mesh.GetPointData().GetNumberOfArrays() and 'unused points' in extras:
        mesh.GetPointData().Initialize()  # the source's normals no longer fit
    random_arrays(rng, mesh)
    return mesh, dict(mesh=kind, points=mesh.GetNumberOfPoints(), extras=extras)


def random_parameters(rng, scale, threshold_scale):
    def log_uniform(lo, hi):
        return float(10 ** rng.uniform(np.log10(lo), np.log10(hi)))
    p = dict(VelocityMethod=int(rng.integers(0, 4)),
             FairingIterations=int(rng.choice([0, 1, 3, 10, 30])),
             FairingStiffness=float(rng.uniform(0, 1)),
             AdaptiveStiffness=bool(rng.random() < 0.3),
             CurvatureFormula=int(rng.integers(0, 2)),
             SingularValueThreshold=log_uniform(1e-6, 1.0),
             ProjectionIterations=int(rng.choice([1, 3, 10, 50])),
             NeighbourhoodRadius=log_uniform(0.3, 10.0),
             CompletionThreshold=log_uniform(1e-3, 3.0),
             RigidDamping=log_uniform(1e-6, 1.0))
    for name in ('LevelSetWeight', 'TotalVelocityWeight', 'CurvatureWeight'):
        p[name] = float(rng.choice([-1.0, 0.0, 1.0])) if rng.random() < 0.15 \
            else log_uniform(1e-3, 1e2)
    # Near the surface level mostly; sometimes outside the field's range.
    p['IsoValue'] = scale * (float(rng.normal(0, 0.05)) if rng.random() < 0.9
                             else float(rng.choice([-2.0, 10.0])) * threshold_scale)
    return p


def iteration(k):
    """One draw: returns a description, raises on a broken invariant."""
    rng = np.random.default_rng([SEED, k])
    source, times, scale, field = random_field(rng)
    mesh, meshinfo = random_mesh(rng)
    params = random_parameters(rng, scale, 1.0)
    requests = list(rng.choice(times, size=int(rng.integers(1, 4))))
    described = dict(field=field, mesh=meshinfo, params=params,
                     requests=[round(float(t), 4) for t in requests])
    tracker, msg = new_tracker(source, mesh, **params)
    status = {}
    for t in requests:
        tracker.UpdateTimeStep(float(t))
        out = tracker.GetOutput()
        try:
            s = check_output(out, mesh, empty_ok=True)
        except AssertionError as e:
            raise AssertionError('%s\n  at t = %g; draw: %s' % (e, t, described))
        for v, c in s['status'].items():
            status[v] = status.get(v, 0) + c
        if s['points']:
            tt = out.GetFieldData().GetArray('TrackedTime').GetValue(0)
            if not (tt <= t + 1e-9):
                raise AssertionError('TrackedTime %g after a request for %g; draw: %s'
                                     % (tt, t, described))
    return dict(status=status, errors=len(msg.errors), warnings=len(msg.warnings),
                empty=out.GetNumberOfPoints() == 0, method=params['VelocityMethod'])


class RandomisedTest(unittest.TestCase):
    def test_random_inputs(self):
        print('\nseed %d (set %sSEED=%d to replay), budget %.0f s' % (SEED, ENV, SEED, SECONDS))
        start = time.monotonic()
        failures, stats = [], dict(iterations=0, empty=0, errors=0, warnings=0, status={},
                                   methods=[0, 0, 0, 0], seconds_max=0.0)
        ks = [int(ONLY)] if ONLY is not None else range(10 ** 9)
        for k in ks:
            if ONLY is None and time.monotonic() - start > SECONDS:
                break
            outcome, value, seconds = run_isolated(lambda: iteration(k), CASE_LIMIT)
            stats['iterations'] += 1
            stats['seconds_max'] = max(stats['seconds_max'], seconds)
            if outcome != 'ok':
                failures.append('iteration %d (%sSEED=%d %sITERATION=%d): %s %s'
                                % (k, ENV, SEED, ENV, k, outcome, value))
                continue
            stats['empty'] += value['empty']
            stats['errors'] += value['errors'] > 0
            stats['warnings'] += value['warnings'] > 0
            stats['methods'][value['method']] += 1
            for v, c in value['status'].items():
                stats['status'][v] = stats['status'].get(v, 0) + c
        print('%d iterations in %.1f s (slowest %.2f s): %d empty outputs, %d with errors, '
              '%d with warnings; methods 0..3: %s; vertex Status counts %s'
              % (stats['iterations'], time.monotonic() - start, stats['seconds_max'],
                 stats['empty'], stats['errors'], stats['warnings'], stats['methods'],
                 dict(sorted(stats['status'].items()))))
        if failures:
            self.fail('seed %d: %d of %d iterations failed:\n%s'
                      % (SEED, len(failures), stats['iterations'], '\n'.join(failures[:10])))


if __name__ == '__main__':
    unittest.main(verbosity=2)
