"""The fluid experiment's harness (experiment 9): SPH particles -> metaball field -> tracker, and
every measure against the particles' own motion.

A scene is a particle series made by Examples/fluids/make_sph_scenes.py (`.pvd` of `.vtp`, point
arrays `id` and `velocity`, sorted by id). The field is vtkMetaballField on it; the tracker's
Surface input is the Flying Edges contour of frame 0, labelled from the particles; any
vtkSurfaceTracker velocity method runs by name (GetVelocityMethodFromName), and beside them the
CEILING: the mesh advected with the particles' own velocity (Shepard-interpolated), then
projected onto the surface (the best a tracker that follows the material can do).

The measures (issue 11), every MEASURE_EVERY frames and at the checkpoints:
- labels: each particle carries the 0.1 m band of its x at the start (floor(x0 / LABEL_BAND));
  the initial mesh takes the labels of its nearest particles (the majority within LABEL_RADIUS,
  else the nearest one) as an integer point array `Label` on the Surface input, which the
  tracker carries; later a vertex is right when its label is the majority label of the
  particles within LABEL_RADIUS (0.04 m) of it (vertices with no particle that near are not
  counted);
- velocity error: median |v - v_ref| / rms |v_ref| over the vertices, v_ref Shepard-interpolated
  (VTK's vtkShepardKernel, power 2) from the particles within the kernel support;
- stopped: the share of vertices with Status 1 (outside the grid) or 2 (degenerate);
- coverage: the share of a fresh Flying Edges contour's points within COVERAGE_CELLS grid cells
  of the tracked mesh's triangles (vtkDistancePolyDataFilter); beside it the surface distance: the tracked vertices' distance to the fresh
  contour (median and 95th percentile, in cells);
- mesh quality: 1st percentile of the triangles' minimum angles, edge length p99 / median;
- folded: the share of triangles that face against the field, where the mesh has folded over
  (the cosine of the triangle's normal and the field's gradient at its centroid, both as the
  start's orientation has them, below -0.5);
- largest step: the longest vertex displacement of a step over the fastest particle's path in
  that step (1 = as far as the fastest particle moves).

All lengths are metres: the scenes are metre-sized (r = 1 cm), so the issue's 0.1 m and 0.04 m
are used as they are (5 and 2 particle spacings); only the tiny test scene's bands are 0.05 m
(LABEL_BANDS).
"""
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, 'Examples', 'fluids'))

import make_sph_scenes  # noqa: E402
import particle_series  # noqa: E402
import runner  # noqa: E402
from runner import contour  # noqa: E402,F401 (fluid.contour for the experiments)

# --- every parameter, in one place ---------------------------------------------------------------
KERNEL_RADIUS = 3.0      # metaball radius, particle radii (1.5 particle spacings)
GRID_SPACING = 1.0       # grid spacing, particle radii (half a particle spacing)
THRESHOLD = 0.4          # metaball threshold: one connected surface at these two ratios
LABEL_BAND = 0.1         # m: a particle's label is floor(x0 / LABEL_BAND)
# The tiny test scene (a 0.2 m block) would have two bands of 0.1 m: its bands are scaled to
# 0.05 m (four labels), so that a label kept by chance is rarer.
LABEL_BANDS = {'tiny': 0.05}
LABEL_RADIUS = 0.04      # m: a vertex's reference label is the majority within this radius
COVERAGE_CELLS = 1.5     # a fresh contour point is covered within this many cells of the mesh
MEASURE_EVERY = 5        # frames between the measures but % stopped and the largest step
#                          (which are taken every frame), and at every checkpoint
CHECKPOINTS = [0.2, 0.6, 1.4]  # s, and the last frame
BOUNDS = {  # the field's box
    'container': 'ModelBounds = the container (as in issue 11: the fluid touches the grid faces)',
    'auto': 'vtkMetaballField\'s automatic bounds (the particles\' support over all time steps '
            '+ 4 cells)',
}
CEILING = 'ceiling'
TINY_PVD = os.path.join(ROOT, 'Testing', 'Data', 'Fluids', 'tiny', 'particles.pvd')


VARIANTS = {'remesh': ('Remeshing', True), 'topology': ('TopologyChange', True),
            'fixed': ('TopologyChange', False)}


def method_variant(name):
    """(velocity method name, {tracker option: value}) of a name such as 'rigid+remesh+topology'
    ('+remesh': Remeshing on, '+topology': TopologyChange on, '+fixed': TopologyChange off, the
    mesh's topology fixed, whatever the default)."""
    base, *flags = name.split('+')
    for f in flags:
        if f not in VARIANTS:
            raise ValueError('unknown variant %r in %r (%s)' % (f, name, ', '.join(VARIANTS)))
    return base, dict(VARIANTS[f] for f in flags)


def method_id(name):
    """The tracker's VelocityMethod for a name (any method the filter knows, with variants),
    else exit."""
    from surfacetracking import vtkSurfaceTracker
    m = vtkSurfaceTracker.GetVelocityMethodFromName(method_variant(name)[0])
    if m < 0:
        raise ValueError('unknown velocity method %r' % name)
    return m


def method_title(name):
    if name == CEILING:
        return 'ceiling: particle velocity + projection'
    from surfacetracking import vtkSurfaceTracker
    options = method_variant(name)[1]
    return vtkSurfaceTracker.GetVelocityMethodTitle(method_id(name)) + ''.join(
        (' + ' if on else ' - ') + o for o, on in options.items())


def scene_info(pvd):
    """info.json beside a scene's particles.pvd (particle radius, container, fps, ...)."""
    import json
    with open(os.path.join(os.path.dirname(os.path.abspath(pvd)), 'info.json')) as f:
        return json.load(f)


def checkpoints(times, quick=False):
    """The checkpoint times present in the series, and the last frame."""
    end = times[-1]
    chosen = [t for t in CHECKPOINTS if t < end - 1e-9]
    return chosen + [float(end)]


# --- particles ------------------------------------------------------------------------------------
def numpy_of(array):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(array)


def vtk_of(values, name):
    from vtkmodules.util.numpy_support import numpy_to_vtk
    a = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    a.SetName(name)
    return a


def point_cloud(x, arrays=None):
    """A vtkPolyData of points (no cells) with point arrays {name: values}."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    p = vtkPoints()
    p.SetDataTypeToDouble()
    p.SetData(vtk_of(np.asarray(x, dtype=np.float64), 'Points'))
    poly = vtkPolyData()
    poly.SetPoints(p)
    for name, values in (arrays or {}).items():
        poly.GetPointData().AddArray(vtk_of(values, name))
    return poly


def labels_of(x0, band=LABEL_BAND):
    """Each particle's label: the `band`-wide band of its x at the start."""
    return np.floor(np.asarray(x0)[:, 0] / band).astype(np.int64)


class Particles:
    """One frame's particles with their labels, and interpolation from them (VTK's
    vtkPointInterpolator with a static point locator)."""

    def __init__(self, poly, labels, n_labels):
        self.x = numpy_of(poly.GetPoints().GetData()).astype(np.float64)
        self.v = numpy_of(poly.GetPointData().GetArray('velocity')).astype(np.float64)
        self.labels = labels
        onehot = np.zeros((len(labels), n_labels))
        onehot[np.arange(len(labels)), labels - labels.min() if len(labels) else 0] = 1.0
        self.label0 = labels.min()
        self.cloud = point_cloud(self.x, {'velocity': self.v, 'Label': labels.astype(np.float64),
                                          'LabelOneHot': onehot})
        self.locator = None

    def _interpolate(self, points, kernel, array):
        from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator
        from vtkmodules.vtkFiltersPoints import vtkPointInterpolator
        if self.locator is None:
            self.locator = vtkStaticPointLocator()
            self.locator.SetDataSet(self.cloud)
            self.locator.BuildLocator()
        probe = point_cloud(points)
        f = vtkPointInterpolator()
        f.SetInputData(probe)
        f.SetSourceData(self.cloud)
        f.SetLocator(self.locator)
        f.SetKernel(kernel)
        f.SetNullPointsStrategyToMaskPoints()
        f.SetValidPointsMaskArrayName('Valid')
        for name in ('velocity', 'Label', 'LabelOneHot'):
            if name != array:
                f.AddExcludedArray(name)
        f.PassPointArraysOff()
        f.Update()
        out = f.GetOutput().GetPointData()
        valid = numpy_of(out.GetArray('Valid')).astype(bool)
        return numpy_of(out.GetArray(array)).copy(), valid

    def shepard_velocity(self, points, support):
        """(v (m, 3), valid (m,)): Shepard interpolation (power 2) of the particles within
        `support`; invalid where none is."""
        from vtkmodules.vtkFiltersPoints import vtkShepardKernel
        k = vtkShepardKernel()
        k.SetKernelFootprintToRadius()
        k.SetRadius(support)
        k.SetPowerParameter(2.0)
        v, valid = self._interpolate(points, k, 'velocity')
        v[~valid] = 0.0
        return v.reshape(-1, 3), valid

    def majority_label(self, points, radius=LABEL_RADIUS):
        """(label (m,), valid (m,)): the most frequent label of the particles within `radius`."""
        from vtkmodules.vtkFiltersPoints import vtkLinearKernel
        k = vtkLinearKernel()  # equal weights: the interpolated one-hot is the label histogram
        k.SetKernelFootprintToRadius()
        k.SetRadius(radius)
        share, valid = self._interpolate(points, k, 'LabelOneHot')
        share = share.reshape(len(points), -1)
        return np.argmax(share, axis=1) + self.label0, valid

    def nearest_label(self, points):
        from vtkmodules.vtkFiltersPoints import vtkVoronoiKernel
        lab, _ = self._interpolate(points, vtkVoronoiKernel(), 'Label')
        return np.rint(lab).astype(np.int64)


# --- field, contour, projection -------------------------------------------------------------------
def make_field(source, info, bounds):
    """vtkMetaballField of the particles: radius KERNEL_RADIUS r, spacing GRID_SPACING r,
    threshold THRESHOLD; `bounds` 'container' (the container box) or 'auto'."""
    from surfacetracking import vtkMetaballField
    r = info['particle_radius']
    field = vtkMetaballField()
    field.SetInputConnection(source.GetOutputPort())
    field.SetDefaultRadius(KERNEL_RADIUS * r)
    field.SetThreshold(THRESHOLD)
    field.SetSampleSpacing(GRID_SPACING * r)
    if bounds == 'container':
        c = info['container']
        field.SetModelBounds(c[0], c[3], c[1], c[4], c[2], c[5])
    elif bounds != 'auto':
        raise ValueError('bounds %r' % bounds)
    return field


def tracked_ids(mesh):
    """The mesh's TrackedPointId (None when the tracker does not change the mesh)."""
    a = mesh.GetPointData().GetArray('TrackedPointId')
    return None if a is None else numpy_of(a).astype(np.int64).copy()


def triangles(mesh):
    return numpy_of(mesh.GetPolys().GetConnectivityArray()).astype(np.int64).reshape(-1, 3)


def initial_labels(particles, pts):
    """The labels the initial mesh takes from its nearest particles: the majority label within
    LABEL_RADIUS (the measure's own reference, so the start agrees by construction), or the
    nearest particle's where none is that near."""
    lab, valid = particles.majority_label(pts)
    lab[~valid] = particles.nearest_label(pts[~valid]) if (~valid).any() else lab[~valid]
    return lab


def labelled_mesh(image, particles):
    """The contour of frame 0 with point arrays Label (int, initial_labels) and Stripes (Label
    mod 2, for renderings)."""
    mesh = contour(image)
    pts = numpy_of(mesh.GetPoints().GetData()).astype(np.float64)
    lab = initial_labels(particles, pts)
    mesh.GetPointData().AddArray(vtk_of(lab.astype(np.int32), 'Label'))
    mesh.GetPointData().AddArray(vtk_of((lab % 2).astype(np.float64), 'Stripes'))
    return mesh


class Projector:
    """Newton projection onto f = 0 of one field frame: f and grad f trilinear
    (vtkImageGradient's central differences, vtkProbeFilter)."""

    def __init__(self, image):
        from vtkmodules.vtkCommonDataModel import vtkImageData
        from vtkmodules.vtkImagingGeneral import vtkImageGradient
        g = vtkImageGradient()
        g.SetInputData(image)
        g.SetDimensionality(3)
        g.HandleBoundariesOn()
        g.Update()
        self.image = vtkImageData()
        self.image.ShallowCopy(image)
        grad = g.GetOutput().GetPointData().GetScalars()
        grad.SetName('Gradient')
        self.image.GetPointData().AddArray(grad)
        self.h = min(image.GetSpacing())

    def sample(self, x):
        from vtkmodules.vtkFiltersCore import vtkProbeFilter
        probe = vtkProbeFilter()
        probe.SetInputData(point_cloud(x))
        probe.SetSourceData(self.image)
        probe.Update()
        pd = probe.GetOutput().GetPointData()
        valid = numpy_of(pd.GetArray('vtkValidPointMask')).astype(bool)
        return (numpy_of(pd.GetArray('Metaball')).astype(np.float64),
                numpy_of(pd.GetArray('Gradient')).astype(np.float64).reshape(-1, 3), valid)

    def project(self, x, iterations=6):
        """x moved onto f = 0 (at most one cell per iteration); (x, projected mask). Points on a
        flat part of the field (no gradient) or off the grid stay."""
        x = x.copy()
        for k in range(iterations + 1):
            f, g, valid = self.sample(x)
            g2 = (g * g).sum(1)
            usable = valid & (g2 > 1e-12 * max(g2.max(), 1e-300))
            d = np.zeros_like(x)
            d[usable] = -(f[usable] / g2[usable])[:, None] * g[usable]
            n = np.linalg.norm(d, axis=1)
            if k == iterations:  # on the surface: within a tenth of a cell by the Newton step
                return x, usable & (n < 0.1 * self.h)
            big = n > self.h
            d[big] *= (self.h / n[big])[:, None]
            x += d


# --- measures -------------------------------------------------------------------------------------
def coverage_and_distance(fresh, mesh, h):
    """(share of `fresh`'s points within COVERAGE_CELLS cells of `mesh`'s triangles, median and
    95th percentile of `mesh`'s vertices' distance to `fresh`, in cells)."""
    from vtkmodules.vtkFiltersGeneral import vtkDistancePolyDataFilter
    if fresh.GetNumberOfPoints() == 0 or mesh.GetNumberOfPoints() == 0:
        return np.nan, np.nan, np.nan
    d = vtkDistancePolyDataFilter()
    d.SetInputData(0, fresh)
    d.SetInputData(1, mesh)
    d.SignedDistanceOff()
    d.ComputeSecondDistanceOn()
    d.ComputeCellCenterDistanceOff()
    d.Update()
    to_mesh = numpy_of(d.GetOutput(0).GetPointData().GetArray('Distance'))
    to_fresh = numpy_of(d.GetOutput(1).GetPointData().GetArray('Distance')) / h
    return (float(np.mean(to_mesh <= COVERAGE_CELLS * h)), float(np.median(to_fresh)),
            float(np.percentile(to_fresh, 95)))


def facing(image, pts, tris):
    """Per triangle: the cosine of its normal and grad f (trilinear, Projector) at its centroid;
    NaN where the field has no gradient there."""
    if len(tris) == 0:
        return np.zeros(0)
    a, b, c = pts[tris[:, 0]], pts[tris[:, 1]], pts[tris[:, 2]]
    n = np.cross(b - a, c - a)
    _, g, valid = Projector(image).sample((a + b + c) / 3.0)
    norm = np.linalg.norm(n, axis=1) * np.linalg.norm(g, axis=1)
    cos = np.full(len(tris), np.nan)
    ok = valid & (norm > 0.0)
    cos[ok] = (n[ok] * g[ok]).sum(1) / norm[ok]
    return cos


def orientation(image, pts, tris):
    """+1 or -1: the sign of the start's triangles against grad f (the median cosine's)."""
    cos = facing(image, pts, tris)
    cos = cos[np.isfinite(cos)]
    return 1.0 if len(cos) == 0 or np.median(cos) >= 0.0 else -1.0


def folded_share(image, pts, tris, sign):
    """The share of triangles facing against the field (sign * cosine < -0.5)."""
    cos = sign * facing(image, pts, tris)
    cos = cos[np.isfinite(cos)]
    return float(np.mean(cos < -0.5)) if len(cos) else np.nan


def edge_ratio(pts, edges):
    """Edge length p99 / median."""
    lengths = np.linalg.norm(pts[edges[:, 0]] - pts[edges[:, 1]], axis=1)
    return float(np.percentile(lengths, 99) / max(np.median(lengths), 1e-300))


def velocity_error(v, v_ref, valid):
    """median |v - v_ref| / rms |v_ref| over the valid vertices."""
    if not valid.any():
        return np.nan
    rms = np.sqrt(np.mean((v_ref[valid] ** 2).sum(1)))
    return float(np.median(np.linalg.norm(v[valid] - v_ref[valid], axis=1)) / max(rms, 1e-300))


def label_agreement(carried, particles, pts):
    ref, valid = particles.majority_label(pts)
    if not valid.any():
        return np.nan
    return float(np.mean(carried[valid] == ref[valid]))


# --- one run --------------------------------------------------------------------------------------
SERIES = ('stopped', 'labels', 'velerr', 'coverage', 'dist_med', 'dist_p95', 'angle_p1',
          'edge_ratio', 'step_ratio', 'folded')


def make_run(scene, pvd, method, bounds, out=None, quick=False, render_times=(), until=None):
    """A run for runner.execute (module fluid): one scene, one method (or CEILING), one box,
    tracked through the frames up to `until` (s; default all)."""
    sim = dict(kind='fluid', scene=scene, pvd=os.path.abspath(pvd), method=method, bounds=bounds,
               quick=bool(quick), until=until)
    info = scene_info(pvd)
    return dict(sim=sim, module='fluid', label='%s/%s [%s bounds]' % (scene, method, bounds),
                cost=info['particles'] * info['frames'] * (0.5 if method == CEILING else 1.0),
                render_times=list(render_times), pvd=out)


def run_one(run):
    """Track one run; a picklable dict of per-frame series, checkpoint rows and snapshots."""
    from vtkmodules.vtkCommonCore import vtkSMPTools
    from surfacetracking import vtkSurfaceTracker
    vtkSMPTools.SetBackend('Sequential')
    sim = run['sim']
    info = scene_info(sim['pvd'])
    source = particle_series.ParticleSeries(sim['pvd'])
    times = np.array(source.times)
    if sim.get('until') is not None:
        times = times[times <= sim['until'] + 1e-9]
    r = info['particle_radius']
    support = KERNEL_RADIUS * r
    field = make_field(source, info, sim['bounds'])
    field.UpdateTimeStep(times[0])
    h = min(field.GetOutput().GetSpacing())
    x0 = numpy_of(source.frame(0).GetPoints().GetData()).astype(np.float64)
    labels = labels_of(x0, LABEL_BANDS.get(sim['scene'], LABEL_BAND))
    n_labels = int(labels.max() - labels.min() + 1)

    def particles(k):
        return Particles(source.frame(k), labels, n_labels)

    p_prev = particles(0)
    mesh0 = labelled_mesh(field.GetOutput(), p_prev)
    tris = triangles(mesh0)
    edges = runner.unique_edges(tris)
    carried = numpy_of(mesh0.GetPointData().GetArray('Label')).astype(np.int64).copy()
    ceiling = sim['method'] == CEILING
    changing = False  # whether the tracker may change the mesh (Remeshing, TopologyChange on)
    polys = mesh0.GetPolys()
    initial_label_values = numpy_of(mesh0.GetPointData().GetArray('Label')).copy()
    if not ceiling:
        tracker = vtkSurfaceTracker()
        tracker.SetInputConnection(field.GetOutputPort())
        tracker.SetSurfaceData(mesh0)
        tracker.SetVelocityMethod(method_id(sim['method']))
        for option, value in method_variant(sim['method'])[1].items():
            getattr(tracker, 'Set' + option)(value)
        changing = bool(tracker.GetRemeshing() or tracker.GetTopologyChange())
        tracker.UpdateTimeStep(times[0])
        out = tracker.GetOutput()
        pts = numpy_of(out.GetPoints().GetData()).astype(np.float64).copy()
        ids = tracked_ids(out)
        if changing:  # the tracker's own triangles and labels (remeshed at the start)
            tris = triangles(out)
            edges = runner.unique_edges(tris)
            carried = numpy_of(out.GetPointData().GetArray('Label')).astype(np.int64).copy()
    else:
        pts, _ = Projector(field.GetOutput()).project(
            numpy_of(mesh0.GetPoints().GetData()).astype(np.float64))
    initial, initial_tris = pts.copy(), tris
    if changing:
        polys = out.GetPolys()
        initial_label_values = carried.copy()
    cps = checkpoints(times, sim['quick'])
    cp_index = sorted({int(np.argmin(np.abs(times - t))) for t in cps})
    render_index = {int(np.argmin(np.abs(times - t))) for t in run.get('render_times', [])}
    n = len(times)
    series = {s: np.full(n, np.nan) for s in SERIES}
    series['stopped'][0] = 0.0
    # at the start, on the labelled contour itself (100 % by construction: the harness's check)
    # (remeshed: on the tracker's remeshed start, its labels carried by the remeshing)
    series['labels'][0] = label_agreement(carried, p_prev, pts if changing else numpy_of(
        mesh0.GetPoints().GetData()).astype(np.float64))
    series['angle_p1'][0] = float(np.percentile(runner.triangle_min_angles(pts, tris), 1))
    series['edge_ratio'][0] = edge_ratio(pts, edges)
    sign = orientation(field.GetOutput(), pts, tris)  # the start's (contour, remeshed or not)
    series['folded'][0] = folded_share(field.GetOutput(), pts, tris, sign)
    snapshots, rows = {}, []
    step_ms = []
    for k in range(1, n):
        dt = times[k] - times[k - 1]
        p_next = particles(k)
        t0 = time.perf_counter()
        if ceiling:
            # midpoint rule with the particles' velocity (frame k-1 at the start; the mean of
            # both frames at the midpoint), then projection onto the surface of frame k
            v0, _ = p_prev.shepard_velocity(pts, support)
            xm = pts + 0.5 * dt * v0
            va, _ = p_prev.shepard_velocity(xm, support)
            vb, _ = p_next.shepard_velocity(xm, support)
            vel = 0.5 * (va + vb)
            field.UpdateTimeStep(times[k])
            new, projected = Projector(field.GetOutput()).project(pts + dt * vel)
            status = np.where(projected, 0, 2)
        else:
            tracker.UpdateTimeStep(times[k])
            out = tracker.GetOutput()
            new = numpy_of(out.GetPoints().GetData()).astype(np.float64).copy()
            vel = numpy_of(out.GetPointData().GetArray('Velocity')).astype(np.float64)
            status = numpy_of(out.GetPointData().GetArray('Status'))
            carried = numpy_of(out.GetPointData().GetArray('Label')).astype(np.int64)
            if changing:  # the point and cell counts change: measure on this frame's mesh
                tris = triangles(out)
                edges = runner.unique_edges(tris)
                polys = out.GetPolys()
        step_ms.append(1000.0 * (time.perf_counter() - t0))
        fastest = np.linalg.norm(p_next.x - p_prev.x, axis=1).max()
        if ceiling or not changing:
            moved = np.linalg.norm(new - pts, axis=1).max()
        else:  # the vertices of both frames (by TrackedPointId)
            new_ids = tracked_ids(out)
            _, a, b = np.intersect1d(ids, new_ids, assume_unique=True, return_indices=True)
            moved = np.linalg.norm(new[b] - pts[a], axis=1).max() if len(a) else np.nan
            ids = new_ids
        series['step_ratio'][k] = float(moved / max(fastest, 1e-300))
        pts = new
        series['stopped'][k] = float(np.mean((status == 1) | (status == 2)))
        if k % MEASURE_EVERY == 0 or k in cp_index:
            v_ref, valid = p_next.shepard_velocity(pts, support)
            series['labels'][k] = label_agreement(carried, p_next, pts)
            series['velerr'][k] = velocity_error(vel, v_ref, valid)
            series['angle_p1'][k] = float(np.percentile(runner.triangle_min_angles(pts, tris), 1))
            series['edge_ratio'][k] = edge_ratio(pts, edges)
            if ceiling:
                image = field.GetOutput()
            else:
                field.UpdateTimeStep(times[k])  # the tracker's own update left it at frame k
                image = field.GetOutput()
            mesh = point_cloud(pts)
            mesh.SetPolys(polys)
            cov, dmed, dp95 = coverage_and_distance(contour(image), mesh, h)
            series['coverage'][k], series['dist_med'][k], series['dist_p95'][k] = cov, dmed, dp95
            series['folded'][k] = folded_share(image, pts, tris, sign)
        if k in render_index:
            snapshots[float(times[k])] = (pts.copy(), carried.copy(), tris.copy())
        p_prev = p_next
    for k in cp_index:
        rows.append(dict(t=float(times[k]), **{s: float(series[s][k]) for s in SERIES}))
    return dict(key=runner.key(run), label=run['label'], sim=sim, times=times, series=series,
                rows=rows, snapshots=snapshots, tris=initial_tris, initial=initial,
                initial_labels=initial_label_values,
                n_vertices=len(initial), n_particles=len(x0), spacing=h,
                dims=list(field.GetOutput().GetDimensions()),
                bounds=list(field.GetOutput().GetBounds()), container=info['container'],
                ms_per_step=float(np.mean(step_ms)) if step_ms else 0.0,
                headline='labels %.0f %% at the end, %.0f %% stopped' % (
                    100 * series['labels'][-1], 100 * series['stopped'][-1]))
