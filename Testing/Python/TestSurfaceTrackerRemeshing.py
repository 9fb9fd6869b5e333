"""vtkSurfaceTracker with Remeshing and TopologyChange: every attribute carried through the filter,
and the mesh following the field's topology.

- Attributes (rotation scene, a quarter revolution): a linear function (double), labels (int),
  texture coordinates (float, the TCoords role) and cell arrays come out in their own types and
  roles; the linear function stays linear within the chord error, labels are never blended,
  TrackedPointId is unique, the per-frame counts are there, and the material error (through
  Displacement) stays small.
- The long rotation run: a whole revolution remeshed, the mesh's quality, size, ids and error.
- Off (the default): the input's points and cells, no TrackedPointId, no counts.
- Two balls fusing and parting again, and a dumbbell pinching in two (Examples/experiments/
  topology_scenes.py): at every third frame the mesh has the field's components, no
  self-intersection, covers the field's contour and lies on it; labels (the ball at the start)
  are back on their ball after the fuse and part.
- The remeshed fluid (the tiny dam break) stays bounded, and with topology change its mesh has
  the area of the field's contour at every third frame.
- A drop falling into a pool (the tiny SPH drop) with TopologyChange: the mesh has the field's
  components at every frame and the labels are carried better than without topology change.
"""
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray, vtkIntArray

from surfacetracking import vtkSurfaceMeshMeasures, vtkSurfaceTracker
from tracking_test_utils import ScenePipeline

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..',
                                'Examples', 'experiments'))
import topology_scenes  # noqa: E402
from topology_scenes import contour, field_source  # noqa: E402

A = np.array([1.0, 2.0, -1.0])  # the painted linear function u = A . x + 0.5


def painted(mesh):
    """The mesh with u (double), label (int: the octant), uv (float TCoords), and cell arrays
    region (int: the side of x = 0) and weight (double)."""
    p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
    u = numpy_to_vtk(p @ A + 0.5, deep=1, array_type=vtkDoubleArray().GetDataType())
    u.SetName('u')
    label = vtkIntArray()
    label.SetName('label')
    for v in ((p[:, 0] > 0) + 2 * (p[:, 1] > 0) + 4 * (p[:, 2] > 0)).astype(int):
        label.InsertNextValue(int(v))
    uv = vtkFloatArray()
    uv.SetName('uv')
    uv.SetNumberOfComponents(2)
    for x in p:
        uv.InsertNextTuple2(x[0], x[1])
    mesh.GetPointData().AddArray(u)
    mesh.GetPointData().AddArray(label)
    mesh.GetPointData().SetTCoords(uv)
    tri = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    region = vtkIntArray()
    region.SetName('region')
    for c in p[tri].mean(1):
        region.InsertNextValue(int(c[0] > 0))
    weight = numpy_to_vtk(np.full(len(tri), 2.5), deep=1)
    weight.SetName('weight')
    mesh.GetCellData().AddArray(region)
    mesh.GetCellData().AddArray(weight)
    return mesh


class Remeshing(unittest.TestCase):
    def test_off_by_default_keeps_the_mesh(self):
        pipe = ScenePipeline(grid=40, frames=60, revolutions=0.1)
        self.assertFalse(pipe.tracker.GetRemeshing())
        self.assertFalse(pipe.tracker.GetTopologyChange())
        pipe.tracker.UpdateTimeStep(0.0)
        n = pipe.tracker.GetOutput().GetNumberOfPoints()
        pipe.tracker.UpdateTimeStep(0.1)
        out = pipe.tracker.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), n)
        self.assertIsNone(out.GetPointData().GetArray('TrackedPointId'))
        self.assertIsNone(out.GetFieldData().GetArray('RemeshSplits'))

    def test_attributes_carried(self):
        pipe = ScenePipeline(grid=48, frames=60, revolutions=0.25)
        pipe.field.UpdateTimeStep(0.0)
        surface = painted(contour(pipe.field.GetOutput()))
        tr = pipe.tracker
        tr.SetSurfaceData(surface)
        tr.SetRemeshing(True)
        h = pipe.spacing
        tr.UpdateTimeStep(0.0)
        start = tr.GetOutput()
        q = [0.0] * 5
        vtkSurfaceMeshMeasures.MeasureQuality(start, q)
        self.assertGreaterEqual(q[1], 20.0, 'min-angle 1st percentile of the remeshed start')
        self.assertLessEqual(q[4] / q[2], 4.0, 'edge p99/p1 of the remeshed start')
        for t in (0.0, 0.25):
            tr.UpdateTimeStep(t)
            out = tr.GetOutput()
            pd, cd = out.GetPointData(), out.GetCellData()
            self.assertNotEqual(out.GetNumberOfPoints(), surface.GetNumberOfPoints())
            self.assertEqual(pd.GetArray('label').GetDataType(), vtkIntArray().GetDataType())
            self.assertEqual(pd.GetArray('u').GetDataType(), vtkDoubleArray().GetDataType())
            self.assertIsNotNone(pd.GetTCoords())
            self.assertEqual(pd.GetTCoords().GetName(), 'uv')
            self.assertEqual(pd.GetTCoords().GetDataType(), vtkFloatArray().GetDataType())
            labels = vtk_to_numpy(pd.GetArray('label'))
            self.assertTrue(set(np.unique(labels)) <= set(range(8)), 'labels never blended')
            region = vtk_to_numpy(cd.GetArray('region'))
            self.assertEqual(len(region), out.GetNumberOfCells())
            self.assertTrue(set(np.unique(region)) <= {0, 1})
            np.testing.assert_allclose(vtk_to_numpy(cd.GetArray('weight')), 2.5)
            ids = vtk_to_numpy(pd.GetArray('TrackedPointId'))
            self.assertEqual(len(np.unique(ids)), len(ids))
            x = vtk_to_numpy(out.GetPoints().GetData())
            x0 = x - vtk_to_numpy(pd.GetArray('Displacement'))  # the material's start position
            u = vtk_to_numpy(pd.GetArray('u'))
            uv = vtk_to_numpy(pd.GetTCoords())
            if t == 0.0:
                # The remeshed start's vertices are the material points: no displacement yet.
                self.assertLess(np.abs(x - x0).max(), 1e-12)
            # Everything rides with the material: u and uv against the carried start position,
            # within the chord error (they were interpolated on the input's chords, and the
            # start positions are the remeshed vertices on the sphere-like blob).
            chord = 0.15 * h
            self.assertLess(np.abs(u - (x0 @ A + 0.5)).max(), chord * np.linalg.norm(A))
            self.assertLess(np.abs(uv - x0[:, :2]).max(), chord * np.sqrt(2.0))
            counts = vtk_to_numpy(out.GetFieldData().GetArray('RemeshSplits'))
            self.assertEqual(len(counts), int(round(t * 60)) + 1)
        error = np.linalg.norm(x - pipe.exact(0.25, x0), axis=1).mean()
        self.assertLess(error, 0.05, 'mean material error after a quarter revolution (sigma 1)')

    def test_long_rotation(self):
        """A whole revolution (120 steps) of the rotation, remeshed at the start and after any
        step where an edge leaves [4/5, 4/3] L (a rigid motion with fairing rarely needs it):
        the mesh stays good and its size steady, the ids unique, and the material error bounded
        (with band flow, the default: 0.03 % of the ball radius at the end, max 0.08 %; with
        rigid completion 2.72 %, 2.25 without remeshing; 40^3)."""
        pipe = ScenePipeline(grid=40, frames=120, revolutions=1.0)
        tr = pipe.tracker
        tr.SetRemeshing(True)
        tr.SetTopologyChange(False)
        tr.UpdateTimeStep(0.0)
        start = tr.GetOutput().GetNumberOfPoints()
        q = [0.0] * 5
        for t in pipe.times()[1:]:
            tr.UpdateTimeStep(t)
        out = tr.GetOutput()
        vtkSurfaceMeshMeasures.MeasureQuality(out, q)
        self.assertGreaterEqual(q[1], 20.0, 'min-angle 1st percentile after a revolution')
        self.assertLessEqual(q[4] / q[2], 4.0, 'edge p99/p1 after a revolution')
        self.assertLess(abs(out.GetNumberOfPoints() / start - 1.0), 0.1, 'steady size')
        pd = out.GetPointData()
        ids = vtk_to_numpy(pd.GetArray('TrackedPointId'))
        self.assertEqual(len(np.unique(ids)), len(ids))
        self.assertEqual(len(vtk_to_numpy(out.GetFieldData().GetArray('RemeshSplits'))), 121)
        x = vtk_to_numpy(out.GetPoints().GetData())
        x0 = x - vtk_to_numpy(pd.GetArray('Displacement'))
        error = np.linalg.norm(x - pipe.exact(1.0, x0), axis=1)
        print(f'\nlong rotation: {start} -> {len(x)} vertices, min-angle p1 {q[1]:.1f}, edge '
              f'p99/p1 {q[4] / q[2]:.2f}, error mean {100 * error.mean():.2f} % max '
              f'{100 * error.max():.2f} %')
        self.assertLess(error.mean(), 0.003, 'mean material error after a revolution (sigma 1)')
        self.assertLess(error.max(), 0.01)

    def track_topology(self, name, grid=40):
        scene = topology_scenes.make_scene(name)
        src, h = field_source(scene, grid)
        src.UpdateTimeStep(scene.t0)
        surface = contour(src.GetOutputDataObject(0))
        ball = vtkIntArray()
        ball.SetName('ball')
        for x in vtk_to_numpy(surface.GetPoints().GetData()):
            ball.InsertNextValue(int(x[0] > 0))
        surface.GetPointData().AddArray(ball)
        tr = vtkSurfaceTracker()
        tr.SetInputConnection(src.GetOutputPort())
        tr.SetSurfaceData(surface)
        tr.SetStartTime(scene.t0)
        tr.SetRemeshing(True)
        tr.SetTopologyChange(True)
        components = []
        for k, t in enumerate(scene.times()):
            tr.UpdateTimeStep(t)  # every frame: a fuse or a split one frame late is a failure
            out = tr.GetOutput()
            src.UpdateTimeStep(t)
            fresh = contour(src.GetOutputDataObject(0))
            mine = vtkSurfaceMeshMeasures.CountComponents(out)
            components.append(mine)
            self.assertEqual(mine, vtkSurfaceMeshMeasures.CountComponents(fresh), f't = {t}')
            self.assertEqual(vtkSurfaceMeshMeasures.CountSelfIntersections(out, 2.0 * h), 0,
                             f'self-intersections at t = {t}')
            d = vtkDoubleArray()
            vtkSurfaceMeshMeasures.Distances(fresh, out, d)
            self.assertGreaterEqual(np.mean(vtk_to_numpy(d) <= h), 0.995, f'coverage, t = {t}')
            vtkSurfaceMeshMeasures.Distances(out, fresh, d)
            self.assertLessEqual(np.mean(vtk_to_numpy(d) > h), 0.005, f'vertices off, t = {t}')
        out = tr.GetOutput()
        self.assertEqual(vtk_to_numpy(out.GetFieldData().GetArray('TopologyFallbacks')).sum(), 0)
        return out, components

    def test_fuse_and_part(self):
        out, components = self.track_topology('merge')
        self.assertEqual(components[0], 2)
        self.assertIn(1, components, 'the balls fuse')
        self.assertEqual(components[-1], 2, 'and part again')
        self.assertGreaterEqual(
            vtk_to_numpy(out.GetFieldData().GetArray('TopologyEvents')).sum(), 2)
        x = vtk_to_numpy(out.GetPoints().GetData())
        ball = vtk_to_numpy(out.GetPointData().GetArray('ball'))
        self.assertGreaterEqual(np.mean(ball == (x[:, 0] > 0)), 0.95, 'labels on their ball')

    def test_dumbbell_pinches(self):
        _, components = self.track_topology('pinch')
        self.assertEqual(components[0], 1)
        self.assertEqual(components[-1], 2, 'the neck pinches in two')

    def test_fuse_and_pinch_on_a_finer_grid(self):
        # On 48^3 the neck parts by less than a cell at first, and the mesh's triangles across
        # it are not off the surface: the split is found by the components (Topology.h).
        for name in ('merge', 'pinch'):
            _, components = self.track_topology(name, grid=48)
            self.assertEqual(components[-1], 2, name)

    def fluid_tracker(self, topology):
        """The tiny dam break (container bounds) with Remeshing on, labelled as in exp9."""
        import fluid
        source = fluid.particle_series.ParticleSeries(fluid.TINY_PVD)
        field = fluid.make_field(source, fluid.scene_info(fluid.TINY_PVD), 'container')
        field.UpdateTimeStep(source.times[0])
        x0 = vtk_to_numpy(source.frame(0).GetPoints().GetData()).astype(np.float64)
        labels = fluid.labels_of(x0)
        particles = fluid.Particles(source.frame(0), labels, int(labels.max() - labels.min() + 1))
        tr = vtkSurfaceTracker()
        tr.SetInputConnection(field.GetOutputPort())
        tr.SetSurfaceData(fluid.labelled_mesh(field.GetOutput(), particles))
        tr.SetRemeshing(True)
        tr.SetTopologyChange(topology)
        return tr, field, source.times

    @staticmethod
    def area(mesh):
        p = vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)
        t = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        return 0.5 * np.linalg.norm(np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]),
                                    axis=1).sum()

    def test_fluid_remeshing_stays_bounded(self):
        """The tiny dam break remeshed without topology change. It grew without bound before
        splits were refused on edges off the surface and cut only as the longest edge of their
        triangles (1661, 1662, 1848, 5934, 161297 vertices over frames 0-4); now 1661 to 1928
        over frames 0-6 (the mesh folds where the fluid meets itself, so it grows slowly)."""
        tr, _, times = self.fluid_tracker(False)
        tr.UpdateTimeStep(times[0])
        start = tr.GetOutput().GetNumberOfPoints()
        for t in times[1:7]:
            tr.UpdateTimeStep(t)
            out = tr.GetOutput()
            self.assertLessEqual(out.GetNumberOfPoints(), 1.5 * start, f't = {t}')
            self.assertGreater(vtk_to_numpy(out.GetFieldData().GetArray('RemeshSplits'))[-1], 0,
                               'it does remesh')

    def test_fluid_remeshing_with_topology_follows_the_field(self):
        """With TopologyChange the remeshed dam break keeps the field's surface over all its
        frames: the mesh's area within 10 % of the fresh contour's (no fold, no part inside the
        fluid), and its vertices within 1.5 times the start's."""
        tr, field, times = self.fluid_tracker(True)
        tr.UpdateTimeStep(times[0])
        start = tr.GetOutput().GetNumberOfPoints()
        for t in times[1::3]:
            tr.UpdateTimeStep(t)
            out = tr.GetOutput()
            fresh = self.area(contour(field.GetOutput()))
            self.assertLess(abs(self.area(out) / fresh - 1.0), 0.1, f't = {t}')
            self.assertLessEqual(out.GetNumberOfPoints(), 1.5 * start, f't = {t}')

    def test_drop_merges_into_the_pool(self):
        """A drop falling into a pool (Testing/Data/Fluids/tinydrop, SPH, 11 frames; it
        touches the pool at t = 0.12), tracked with TopologyChange on (else the defaults), the initial
        contour labelled drop (1) or pool (0) from the particles: the mesh has the field's
        components at every frame (2, then 1 once the drop is in), the area of its contour
        within 5 % from the second step on, and it carries the labels better than with
        TopologyChange off, whose mesh stays two interpenetrating surfaces. Measured: components
        2, 2, 2, then 1; area 1.19 at the first step (the pool settles and its mesh folds within
        the surface, which topology change does not look for; remeshing mends it: 0.99), then
        within 2 %; labels 0.77 at the end against 0.66 off."""
        import fluid
        pvd = os.path.join(fluid.ROOT, 'Testing', 'Data', 'Fluids', 'tinydrop', 'particles.pvd')

        def track(topology):
            source = fluid.particle_series.ParticleSeries(pvd)
            field = fluid.make_field(source, fluid.scene_info(pvd), 'container')
            field.UpdateTimeStep(source.times[0])
            x0 = vtk_to_numpy(source.frame(0).GetPoints().GetData()).astype(np.float64)
            labels = (x0[:, 2] > 0.14).astype(np.int64)  # above the pool: the drop
            tr = vtkSurfaceTracker()
            tr.SetInputConnection(field.GetOutputPort())
            tr.SetSurfaceData(fluid.labelled_mesh(field.GetOutput(),
                                                  fluid.Particles(source.frame(0), labels, 2)))
            tr.SetTopologyChange(topology)
            rows = []
            for k, t in enumerate(source.times):
                tr.UpdateTimeStep(t)
                out = tr.GetOutput()
                fresh = contour(field.GetOutput())
                x = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
                carried = vtk_to_numpy(out.GetPointData().GetArray('Label'))
                agreement = fluid.label_agreement(
                    carried, fluid.Particles(source.frame(k), labels, 2), x)
                rows.append((t, vtkSurfaceMeshMeasures.CountComponents(out),
                             vtkSurfaceMeshMeasures.CountComponents(fresh),
                             self.area(out) / self.area(fresh), agreement))
            return rows

        on, off = track(True), track(False)
        self.assertEqual(on[0][2], 2, 'the drop above the pool')
        self.assertEqual(on[-1][2], 1, 'the drop in the pool')
        for k, (t, mine, field, area, _) in enumerate(on):
            self.assertEqual(mine, field, f'components at t = {t}')
            self.assertLess(abs(area - 1.0), 0.05 if k > 1 else 0.25, f'area at t = {t}')
        self.assertEqual(off[-1][1], 2, 'without topology change: two surfaces')
        self.assertGreaterEqual(on[-1][4], 0.72)
        self.assertGreater(on[-1][4], off[-1][4] + 0.07, 'labels better than without')

    def test_drop_remeshed_stays_one_manifold_surface(self):
        """The same drop with Remeshing and TopologyChange on and rigid completion (the
        distributed test's setup, Testing/Parallel/TestParallelRemeshing.py): at every frame the
        mesh is manifold and consistently oriented (no edge taken twice in one direction) and
        has the field's components. A topology event's strip between seam chains that do not
        correspond once closed a three-edge hole with a cone on a vertex of another strip (an
        edge with four triangles); the remesher then made those triangles pieces of their own,
        and the mesh had 3 components at t = 0.32 where the field has 1. Such a stitch is now
        refused and the region grows."""
        import fluid
        from surfacetracking import vtkMetaballField
        pvd = os.path.join(fluid.ROOT, 'Testing', 'Data', 'Fluids', 'tinydrop', 'particles.pvd')
        source = fluid.particle_series.ParticleSeries(pvd)
        field = vtkMetaballField()  # as the distributed test's (automatic bounds)
        field.SetInputConnection(source.GetOutputPort())
        field.SetDefaultRadius(0.03)
        field.SetThreshold(0.4)
        field.SetSampleSpacing(0.01)
        field.UpdateTimeStep(source.times[0])
        tr = vtkSurfaceTracker()
        tr.SetInputConnection(field.GetOutputPort())
        tr.SetSurfaceData(contour(field.GetOutput()))
        tr.SetRemeshing(True)
        tr.SetTopologyChange(True)
        tr.SetVelocityMethod(vtkSurfaceTracker.RIGID_COMPLETION)
        events = 0
        for t in source.times:
            tr.UpdateTimeStep(t)
            out = tr.GetOutput()
            cells = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
            edges = np.concatenate([cells[:, [0, 1]], cells[:, [1, 2]], cells[:, [2, 0]]])
            self.assertEqual(len(np.unique(edges, axis=0)), len(edges),
                             f'an edge taken twice in one direction at t = {t}')
            self.assertEqual(vtkSurfaceMeshMeasures.CountComponents(out),
                             vtkSurfaceMeshMeasures.CountComponents(contour(field.GetOutput())),
                             f'components at t = {t}')
            events += int(vtk_to_numpy(out.GetFieldData().GetArray('TopologyEvents')).sum())
        self.assertGreater(events, 0)


if __name__ == '__main__':
    unittest.main()
