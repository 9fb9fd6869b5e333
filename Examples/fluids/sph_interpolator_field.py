#!/usr/bin/python3
"""VTK's vtkSPHInterpolator as the tracker's field source, beside vtkMetaballField: particles ->
an image volume -> vtkSurfaceTracker.

vtkSPHInterpolator sums the SPH kernel (here the cubic spline, smoothing length h = 2r, support
2h) of the particles around every grid point; without mass or density arrays each particle
gets the volume (2r)^3, so the Shepard sum S(x) = sum_j V W(x - x_j) is about 1 inside the fluid
and 0 outside. The tracked surface is S = 0.5: the field is S - 0.5 (fields larger inside, as
the tracker's NormalSpeed expects). SPHField below is a temporal filter: the grid is fixed (the
container box, or given bounds) and every time step interpolates that step's particles.

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 \\
        Examples/fluids/sph_interpolator_field.py [PVD] [--until 1.0] [--method rigid]

PVD defaults to the committed tiny scene (Testing/Data/Fluids/tiny/particles.pvd). Prints, per
second of flow, the vertices stopped and the field's range; --check asserts that the field is
-0.5 far from the fluid and crosses 0 at the particles' surface (used by the tests).
"""
import argparse
import json
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkFiltersPoints import vtkSPHCubicKernel, vtkSPHInterpolator

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import particle_series  # noqa: E402

ISO = 0.5  # the tracked Shepard sum


class SPHField(VTKPythonAlgorithmBase):
    """Particles (vtkPointSet, temporal) -> vtkImageData with point scalars `SPHField` = S - 0.5
    on the fixed grid (origin, spacing, dims)."""

    def __init__(self, origin, spacing, dims, particle_radius):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=1, inputType='vtkPointSet',
                                        nOutputPorts=1, outputType='vtkImageData')
        self.origin, self.spacing, self.dims = list(origin), float(spacing), list(dims)
        self.r = float(particle_radius)

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        info.Set(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT(),
                 [0, self.dims[0] - 1, 0, self.dims[1] - 1, 0, self.dims[2] - 1], 6)
        info.Set(vtkImageData.ORIGIN(), self.origin, 3)
        info.Set(vtkImageData.SPACING(), [self.spacing] * 3, 3)
        return 1  # TIME_STEPS pass through from the input

    def RequestData(self, request, inInfo, outInfo):
        from vtkmodules.vtkCommonDataModel import vtkPointSet
        particles = vtkPointSet.GetData(inInfo[0])
        probe = vtkImageData()
        probe.SetOrigin(self.origin)
        probe.SetSpacing([self.spacing] * 3)
        probe.SetDimensions(self.dims)
        kernel = vtkSPHCubicKernel()
        kernel.SetSpatialStep(2.0 * self.r)  # smoothing length h = particle spacing
        kernel.SetDimension(3)
        sph = vtkSPHInterpolator()
        sph.SetInputData(probe)
        sph.SetSourceData(particles)
        sph.SetKernel(kernel)
        sph.ComputeShepardSumOn()
        sph.SetShepardSumArrayName('ShepardSum')
        sph.SetNullPointsStrategyToNullValue()
        sph.SetNullValue(0.0)
        sph.PassPointArraysOff()
        sph.Update()
        s = vtk_to_numpy(sph.GetOutput().GetPointData().GetArray('ShepardSum'))
        out = vtkImageData.GetData(outInfo)
        out.SetOrigin(self.origin)
        out.SetSpacing([self.spacing] * 3)
        out.SetDimensions(self.dims)
        f = numpy_to_vtk(np.ascontiguousarray(s - ISO, dtype=np.float64), deep=1)
        f.SetName('SPHField')
        out.GetPointData().SetScalars(f)
        return 1


def container_grid(info, cells_per_r=1.0):
    """The container box at spacing r (a whole number of cells per side)."""
    c = np.array(info['container'])
    h = info['particle_radius'] / cells_per_r
    dims = [int(round((c[3 + a] - c[a]) / h)) + 1 for a in range(3)]
    return list(c[:3]), h, dims


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('pvd', nargs='?', default=os.path.join(
        os.path.dirname(os.path.dirname(HERE)), 'Testing', 'Data', 'Fluids', 'tiny',
        'particles.pvd'))
    p.add_argument('--until', type=float, default=1.0, help='track until this time (s)')
    p.add_argument('--method', default='rigid', help='velocity method by name')
    p.add_argument('--check', action='store_true', help='assert the field\'s properties')
    a = p.parse_args(argv)
    from surfacetracking import vtkSurfaceTracker
    with open(os.path.join(os.path.dirname(os.path.abspath(a.pvd)), 'info.json')) as f:
        info = json.load(f)
    series = particle_series.ParticleSeries(a.pvd)
    origin, h, dims = container_grid(info)
    field = SPHField(origin, h, dims, info['particle_radius'])
    field.SetInputConnection(series.GetOutputPort())
    tracker = vtkSurfaceTracker()
    tracker.SetInputConnection(field.GetOutputPort())
    method = vtkSurfaceTracker.GetVelocityMethodFromName(a.method)
    if method < 0:
        sys.exit('unknown method %r' % a.method)
    tracker.SetVelocityMethod(method)
    print('%s: %d particles, grid %s (h = %g m), SPH cubic kernel h = %g m, surface S = %g, '
          'method %s' % (a.pvd, info['particles'], 'x'.join(map(str, dims)), h,
                         2 * info['particle_radius'], ISO, a.method))
    for t in [t for t in series.times if t <= a.until + 1e-9]:
        tracker.UpdateTimeStep(t)
        out = tracker.GetOutput()
        status = vtk_to_numpy(out.GetPointData().GetArray('Status'))
        f = vtk_to_numpy(field.GetOutputDataObject(0).GetPointData().GetScalars())
        if abs(t * info['fps'] - round(t * info['fps'] / 5) * 5) < 1e-6:
            print('  t = %.2f s: %d vertices, %.0f %% stopped, field in [%.3f, %.3f]' % (
                t, out.GetNumberOfPoints(), 100 * np.mean((status == 1) | (status == 2)),
                f.min(), f.max()))
    if a.check:
        f = vtk_to_numpy(field.GetOutputDataObject(0).GetPointData().GetScalars())
        assert abs(f.min() + ISO) < 1e-12, 'the field is -0.5 away from the particles'
        assert f.max() > 0.2, 'S reaches well above 0.5 inside the fluid'
        assert out.GetNumberOfPoints() > 300, 'a tracked surface'
        # the tracked vertices sit on S = 0.5 within a few cells of the outermost particles
        x = vtk_to_numpy(series.frame(series.index(a.until)).GetPoints().GetData())
        from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator
        tracked = vtk_to_numpy(out.GetPoints().GetData())[(status != 1) & (status != 2)]
        loc = vtkStaticPointLocator()
        loc.SetDataSet(series.frame(series.index(a.until)))
        loc.BuildLocator()
        d = np.array([np.linalg.norm(x[loc.FindClosestPoint(v)] - v) for v in tracked])
        assert np.median(d) < 3 * info['particle_radius'], np.median(d)
        print('checks passed (median distance of the tracked vertices to the nearest particle '
              '%.4f m)' % np.median(d))
    return 0


if __name__ == '__main__':
    sys.exit(main())
