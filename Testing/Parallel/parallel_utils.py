"""Shared pieces of the parallel tests: the scenes (metaball fields written as .pvd series of .vti
frames, which ParaView's reader splits between ranks; the tiny SPH dam break of Testing/Data as a
particle series through the Metaball Field), the serial reference run, and the comparison of a
distributed result with it.

The grids are longer along x than along y and z, so that ParaView's extent translator (block
mode: the longest axis first) cuts the first piece boundary across x, the direction the scenes
move in: the rotation turns the blob across it, the translation carries the ball through it, the
dam break's water runs along x."""
import os
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkStaticPointLocator, vtkPolyData
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

from surfacetracking import vtkMetaballField, vtkPaperSceneSource, vtkSurfaceTracker

# name: (paper scene, frames per revolution, revolutions, grid dimensions)
SCENES = {
    'rotation': (vtkPaperSceneSource.ROTATION, 48, 0.25, (44, 32, 28)),
    'translation': (vtkPaperSceneSource.TRANSLATION, 24, 0.5, (44, 28, 28)),
}
# The SPH scene (a particle series): the tiny dam break, 245 particles, 26 frames; the Metaball
# Field with automatic bounds (the container: 0.4 x 0.16 x 0.3, longest along x), the parameters
# of the plugin's particle test.
FLUID = 'fluid'
FLUID_FIELD = dict(DefaultRadius=0.03, Threshold=0.4, SampleSpacing=0.01)
# A drop falling into a pool (Testing/Data/Fluids/tinydrop, 324 particles, 11 frames; it touches
# the pool at t = 0.12), with the same field: the scene of topology change (the container is
# longest along z, so the first piece boundary cuts across z, between the drop and the pool).
DROP = 'drop'


def mpi_controller():
    """The global controller of pvbatch under MPI, this process's rank and the process count."""
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    controller = vtkMultiProcessController.GetGlobalController()
    assert controller is not None and controller.IsA('vtkMPIController'), 'needs pvbatch under MPI'
    return controller, controller.GetLocalProcessId(), controller.GetNumberOfProcesses()


def output_base():
    """Where the tests write (ctest's SURFACETRACKING_TEST_OUTPUT, else the temporary folder)."""
    return os.environ.get('SURFACETRACKING_TEST_OUTPUT', tempfile.gettempdir())


def fluid_series(name=FLUID):
    folder = 'tinydrop' if name == DROP else 'tiny'
    return os.path.join(os.environ['SURFACETRACKING_DATA'], 'Fluids', folder, 'particles.pvd')


def particle_series(pvd):
    return pvd in (fluid_series(FLUID), fluid_series(DROP))

STATUS_NAMES = {0: 'tracked', 1: 'outside grid', 2: 'degenerate', 3: 'undetermined'}


def write_series(name, folder):
    """The scene's field as folder/field.pvd + frame_NNN.vti (inline binary: VTK 9.2's XML readers
    cannot read appended data with Debian 12's expat); returns the .pvd path and the times. The
    fluid scene is the particle series as it is."""
    if name in (FLUID, DROP):
        from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
        from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
        reader = vtkPVDReader()
        reader.SetFileName(fluid_series(name))
        reader.UpdateInformation()
        return fluid_series(name), list(reader.GetOutputInformation(0).Get(SDDP.TIME_STEPS()))
    kind, frames, revolutions, dims = SCENES[name]
    scene = vtkPaperSceneSource()
    scene.SetScene(kind)
    scene.SetFramesPerRevolution(frames)
    scene.SetRevolutions(revolutions)
    bounds = [0.0] * 6
    scene.GetSuggestedBounds(bounds)
    # Stretch x so that it is the longest axis in grid points at equal spacing.
    h = max((bounds[3] - bounds[2]) / (dims[1] - 1), (bounds[5] - bounds[4]) / (dims[2] - 1))
    centre = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    model = []
    for a in range(3):
        half = h * (dims[a] - 1) / 2
        model += [centre[a] - half, centre[a] + half]
    field = vtkMetaballField()
    field.SetInputConnection(scene.GetOutputPort())
    field.SetModelBounds(model)
    field.SetSampleDimensions(*dims)
    field.SetThreshold(scene.GetSuggestedThreshold())
    os.makedirs(folder, exist_ok=True)
    times = [k / frames for k in range(scene.GetNumberOfTimeSteps())]
    entries = []
    for k, t in enumerate(times):
        field.UpdateTimeStep(t)
        writer = vtkXMLImageDataWriter()
        writer.SetInputData(field.GetOutput())
        writer.SetDataModeToBinary()
        writer.SetFileName(os.path.join(folder, 'frame_%03d.vti' % k))
        writer.Write()
        entries.append('    <DataSet timestep="%r" part="0" file="frame_%03d.vti"/>' % (t, k))
    path = os.path.join(folder, 'field.pvd')
    with open(path, 'w') as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                '  <Collection>\n%s\n  </Collection>\n</VTKFile>\n' % '\n'.join(entries))
    return path, times


# The velocity methods of the distributed runs: the default, band flow (its fits synced between
# the ranks), and rigid completion (the previous default). Remeshing and topology change run
# distributed too, not bitwise the serial result (TestParallelRemeshing checks invariants).
DISTRIBUTED_METHODS = {'band flow': vtkSurfaceTracker.BAND_FLOW,
                       'rigid completion': vtkSurfaceTracker.RIGID_COMPLETION}


def serial_reference(pvd, t, method=None):
    """The tracker on one process, plain VTK: ParaView's PVD reader class -> vtkSurfaceTracker,
    at time t. Returns a copy of the output (and keeps nothing else alive)."""
    from paraview.modules.vtkPVVTKExtensionsIOCore import vtkPVDReader
    reader = vtkPVDReader()
    reader.SetFileName(pvd)
    tracker = vtkSurfaceTracker()
    field = field_of(reader, pvd)  # kept alive while the tracker runs
    tracker.SetInputConnection(field.GetOutputPort())
    if method is not None:
        tracker.SetVelocityMethod(method)
    tracker.UpdateTimeStep(t)
    out = vtkPolyData()
    out.DeepCopy(tracker.GetOutput())
    return out


def field_of(reader, pvd):
    """The field a series' reader gives: itself, or for the particle series the Metaball Field
    on it (plain VTK)."""
    if not particle_series(pvd):
        return reader
    field = vtkMetaballField()
    field.SetInputConnection(reader.GetOutputPort())
    field.SetDefaultRadius(FLUID_FIELD['DefaultRadius'])
    field.SetThreshold(FLUID_FIELD['Threshold'])
    field.SetSampleSpacing(FLUID_FIELD['SampleSpacing'])
    return field


def owned_points(mesh):
    """Indices of the points a distributed output owns (vtkGhostType without DUPLICATEPOINT)."""
    ghosts = mesh.GetPointData().GetArray('vtkGhostType')
    n = mesh.GetNumberOfPoints()
    if ghosts is None:
        return np.arange(n)
    return np.nonzero((vtk_to_numpy(ghosts) & 1) == 0)[0]


def compare(result, reference, tolerance=1e-9, report=None):
    """Failures (strings) of a distributed result against the serial reference: distributed (its
    points carry vtkGhostType: not gathered onto one rank); the same number of points; the points
    matched by their initial position (point - Displacement); each within tolerance of its serial
    position; every point array of the reference equal (within tolerance relative to the array's
    largest value; NaN where the serial value is NaN); no vertex stopped that the serial run did
    not stop. report (a dict): the largest distance and whether the points are bitwise equal."""
    failures = []
    if result.GetPointData().GetArray('vtkGhostType') is None:
        failures.append('not distributed (no vtkGhostType: gathered onto one rank)')
    keep = owned_points(result)
    n, m = len(keep), reference.GetNumberOfPoints()
    if n != m:
        return ['%d points (owned), serial %d' % (n, m)]
    if m == 0:
        return ['the serial run has no points']
    X = vtk_to_numpy(result.GetPoints().GetData()).astype(float)[keep]
    Xs = vtk_to_numpy(reference.GetPoints().GetData()).astype(float)
    D = vtk_to_numpy(result.GetPointData().GetArray('Displacement'))[keep]
    Ds = vtk_to_numpy(reference.GetPointData().GetArray('Displacement'))
    # Match by initial position (a contour's points are distinct, well above round-off apart).
    initial = vtkPoints()
    initial.SetDataTypeToDouble()
    for p in Xs - Ds:
        initial.InsertNextPoint(*p)
    cloud = vtkPolyData()
    cloud.SetPoints(initial)
    locator = vtkStaticPointLocator()
    locator.SetDataSet(cloud)
    locator.BuildLocator()
    match = np.array([locator.FindClosestPoint(*p) for p in X - D])
    gap = np.linalg.norm((Xs - Ds)[match] - (X - D), axis=1).max()
    if len(set(match.tolist())) != m or gap > 1e-7:
        return ['points do not match the serial run one to one by initial position (gap %g)' % gap]
    err = np.linalg.norm(X - Xs[match], axis=1).max()
    if report is not None:
        report['distance'] = err
        report['bitwise'] = bool(np.array_equal(X, Xs[match]))
    if not err <= tolerance:
        failures.append('largest distance to the serial point %g > %g' % (err, tolerance))
    pd, pds = result.GetPointData(), reference.GetPointData()
    for k in range(pds.GetNumberOfArrays()):
        name = pds.GetArrayName(k)
        a = pd.GetArray(name)
        if a is None:
            failures.append('point array %s missing' % name)
            continue
        va = vtk_to_numpy(a)[keep].astype(float)
        vs = vtk_to_numpy(pds.GetArray(k))[match].astype(float)
        if va.shape != vs.shape or not np.array_equal(np.isnan(va), np.isnan(vs)):
            failures.append('point array %s differs in shape or NaNs' % name)
            continue
        va, vs = np.nan_to_num(va), np.nan_to_num(vs)
        scale = max(1.0, np.abs(vs).max()) if vs.size else 1.0
        if not (np.abs(va - vs).max(initial=0.0) <= tolerance * scale):
            failures.append('point array %s differs (largest difference %g)'
                            % (name, np.abs(va - vs).max()))
    status = vtk_to_numpy(pd.GetArray('Status'))[keep]
    serial_status = vtk_to_numpy(pds.GetArray('Status'))[match]
    stopped = np.isin(status, (1, 2)) & ~np.isin(serial_status, (1, 2))
    if stopped.any():
        failures.append('%d vertices stopped that the serial run moves' % stopped.sum())
    return failures


def status_summary(mesh):
    if mesh.GetPointData().GetArray('Status') is None:
        return 'no Status array'
    status = vtk_to_numpy(mesh.GetPointData().GetArray('Status'))[owned_points(mesh)]
    return ', '.join('%d %s' % ((status == s).sum(), STATUS_NAMES[s])
                     for s in sorted(STATUS_NAMES) if (status == s).any())
