"""Every parameter of the Section 4 experiments, in one place, and the pipeline that uses them.

The paper gives no sizes, thresholds or frame counts; these are ours. Lengths are in units of the
ball radius sigma (BALL_RADIUS), time in revolutions (or translation periods). The mesh is always
the Flying Edges contour of frame 0 on the same grid as the field ("mesh resolution = grid"), so
refining the grid refines the mesh too.

`GRID` is the number of grid points along the longest side of the scene's box; the spacing is the
same on all three axes (the box is enlarged to a whole number of cells), so the field is isotropic.
"""
import copy

import numpy as np

from surfacetracking import vtkMetaballField, vtkPaperSceneSource, vtkSurfaceTracker

# --- the scenes -------------------------------------------------------------------------------
BALL_RADIUS = 1.0          # sigma: every length below is in units of it
CIRCLE_RADIUS = 0.5        # ROTATION / ORBIT circle (FUSED_ROTATION: 0.8 x this), in sigma
TRANSLATION_SPEED = 0.5    # TRANSLATION: sigma per unit time
GRID = 48                  # grid points along the longest side (mesh = contour on this grid)
FRAMES_PER_REVOLUTION = 120

METHODS = [  # (short name, vtkSurfaceTracker.VelocityMethod, label)
    ('normal', int(vtkSurfaceTracker.NORMAL_VELOCITY), 'normal velocity'),
    ('total', int(vtkSurfaceTracker.TOTAL_VELOCITY), 'total velocity'),
    ('curvature', int(vtkSurfaceTracker.CURVATURE_INVARIANCE), 'curvature invariance'),
    ('rigid', int(vtkSurfaceTracker.RIGID_COMPLETION), 'rigid completion'),
    ('band', int(vtkSurfaceTracker.BAND_FLOW), 'band flow'),
]
METHOD_NAMES = [m[0] for m in METHODS]
METHOD_ID = {m[0]: m[1] for m in METHODS}
METHOD_LABEL = {m[0]: m[2] for m in METHODS}

# Per scene: the source's scene, the time range (revolutions; translation periods), the grid, and
# which paper figure it reproduces. The threshold is the source's suggested one (0.3, fused 0.8);
# radii, weights and centres are the source's (printed by describe()).
SCENES = {
    'translation': dict(scene=int(vtkPaperSceneSource.TRANSLATION), revolutions=2.0, grid=GRID,
                        paper='Fig. 2', title='one ball translating'),
    'rotation': dict(scene=int(vtkPaperSceneSource.ROTATION), revolutions=3.0, grid=GRID,
                     paper='Fig. 6/7', title='three balls rotating about their centre'),
    'fused_rotation': dict(scene=int(vtkPaperSceneSource.FUSED_ROTATION), revolutions=3.0, grid=GRID,
                           paper='-', title='three fused balls rotating (one blob)'),
    'screw': dict(scene=int(vtkPaperSceneSource.SCREW), revolutions=3.0, grid=GRID,
                  paper='-', title='four unequal balls, screw motion'),
    # 30 revolutions x 120 frames = 3600 steps per method: a 32-point grid (582 vertices) keeps
    # each run to about a minute.
    'orbit': dict(scene=int(vtkPaperSceneSource.ORBIT), revolutions=30.0, grid=32,
                  paper='Fig. 8/9', title='one ball orbiting'),
    # Not rigid: the ROTATION scene's three balls at t = 0 seen through a time-varying affine map
    # A(t) (warped.py): x stretched by 1 + a sin(2 pi t), xy shear b sin(4 pi t), z squeezed by
    # 1 - c sin(2 pi t). The balls move apart and back together at different speeds and deform;
    # exact motion x = A(t) x0. 'revolutions' = periods of A.
    'nonrigid': dict(scene=None, warp=dict(stretch=0.35, shear=0.25, squeeze=0.2),
                     revolutions=2.0, grid=GRID, paper='-',
                     title='three balls moving apart and together (affine warp, not rigid)'),
}

# --quick: every experiment at a size that runs in seconds (for the tests; the numbers are not
# meant to be read). Applied as: grid, frames per revolution, revolutions x scale.
QUICK = dict(grid=20, frames=24, revolution_scale=1.0 / 12.0, orbit_revolutions=0.5)

# The tracker's defaults, read from the filter itself so that they cannot drift.
_t = vtkSurfaceTracker()
TRACKER_DEFAULTS = dict(
    FairingIterations=_t.GetFairingIterations(), FairingStiffness=_t.GetFairingStiffness(),
    AdaptiveStiffness=bool(_t.GetAdaptiveStiffness()), LevelSetWeight=_t.GetLevelSetWeight(),
    TotalVelocityWeight=_t.GetTotalVelocityWeight(), CurvatureWeight=_t.GetCurvatureWeight(),
    SingularValueThreshold=_t.GetSingularValueThreshold(),
    NeighbourhoodRadius=_t.GetNeighbourhoodRadius(),
    CompletionThreshold=_t.GetCompletionThreshold(), RigidDamping=_t.GetRigidDamping(),
    FairingProjection=_t.GetFairingProjection(), ProjectionIterations=_t.GetProjectionIterations())
del _t
PAPER_WEIGHTS = dict(TotalVelocityWeight=1.0, CurvatureWeight=1.0, LevelSetWeight=1.0)


def scene_config(name, quick=False, **overrides):
    """The parameters of scene `name` (a copy), quick-sized when asked, then `overrides`
    (grid, frames, revolutions) where not None."""
    cfg = copy.deepcopy(SCENES[name])
    cfg['name'] = name
    cfg['frames'] = FRAMES_PER_REVOLUTION
    if quick:
        cfg['grid'] = QUICK['grid']
        cfg['frames'] = QUICK['frames']
        if name == 'orbit':
            cfg['revolutions'] = QUICK['orbit_revolutions']
        else:
            cfg['revolutions'] = cfg['revolutions'] * QUICK['revolution_scale']
    for k, v in overrides.items():
        if v is not None:
            cfg[k] = v
    return cfg



def configs(args, names):
    """scene_config of each named scene with the sizes of the command line's args."""
    return [scene_config(name, quick=args.quick, grid=args.grid, frames=args.frames,
                         revolutions=args.revolutions) for name in names]

def make_source(name, frames, revolutions):
    """The scene's source: a vtkPaperSceneSource, or for a warped scene a warped.WarpedBalls
    (same GetNumberOfTimeSteps / GetSuggestedBounds / GetSuggestedThreshold / TransformPoints)."""
    warp = SCENES[name].get('warp')
    if warp is not None:
        import warped
        c, r, w = particles('rotation')  # the paper's three balls at t = 0
        return warped.WarpedBalls(c, r, w, vtkPaperSceneSource().GetSuggestedThreshold(),
                                  frames_per_period=frames, periods=revolutions, **warp)
    source = vtkPaperSceneSource()
    source.SetScene(SCENES[name]['scene'])
    source.SetBallRadius(BALL_RADIUS)
    source.SetCircleRadius(CIRCLE_RADIUS)
    source.SetTranslationSpeed(TRANSLATION_SPEED)
    source.SetFramesPerRevolution(int(frames))
    source.SetRevolutions(float(revolutions))
    return source


def grid_geometry(source, grid):
    """ModelBounds and SampleDimensions with the same spacing on every axis: `grid` points along
    the longest side of the source's suggested box, the other sides enlarged to whole cells."""
    b = [0.0] * 6
    source.GetSuggestedBounds(b)
    lengths = [b[1] - b[0], b[3] - b[2], b[5] - b[4]]
    h = max(lengths) / (grid - 1)
    dims, bounds = [], []
    for a in range(3):
        n = int(np.ceil(lengths[a] / h - 1e-9)) + 1
        centre = 0.5 * (b[2 * a] + b[2 * a + 1])
        half = 0.5 * (n - 1) * h
        dims.append(n)
        bounds += [centre - half, centre + half]
    return bounds, dims, h


class Pipeline:
    """scene source -> metaball field -> tracker, for one scene configuration."""

    def __init__(self, cfg, method='curvature', tracker_params=None, surface=None):
        self.cfg = cfg
        self.source = make_source(cfg['name'], cfg['frames'], cfg['revolutions'])
        if SCENES[cfg['name']].get('warp') is not None:
            import warped
            self.field = warped.WarpedField(self.source)
        else:
            self.field = vtkMetaballField()
            self.field.SetInputConnection(self.source.GetOutputPort())
        self.bounds, self.dims, self.spacing = grid_geometry(self.source, cfg['grid'])
        self.field.SetModelBounds(self.bounds)
        self.field.SetSampleDimensions(self.dims)
        self.threshold = self.source.GetSuggestedThreshold()
        self.field.SetThreshold(self.threshold)
        self.tracker = vtkSurfaceTracker()
        self.tracker.SetInputConnection(self.field.GetOutputPort())
        if surface is not None:
            self.tracker.SetSurfaceData(surface)
        self.tracker.SetVelocityMethod(METHOD_ID[method])
        for k, v in (tracker_params or {}).items():
            getattr(self.tracker, 'Set' + k)(v)

    def times(self):
        n = self.source.GetNumberOfTimeSteps()
        return np.arange(n) / float(self.cfg['frames'])


def particles(name, t=0.0):
    """Centres, radii and weights of scene `name`'s particles at time t."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    source = make_source(name, FRAMES_PER_REVOLUTION, 1.0)
    source.UpdateTimeStep(t)
    out = source.GetOutput()
    return (vtk_to_numpy(out.GetPoints().GetData()).copy(),
            vtk_to_numpy(out.GetPointData().GetArray('Radius')).copy(),
            vtk_to_numpy(out.GetPointData().GetArray('Weight')).copy())


def describe(names=None, cfgs=None):
    """Human-readable parameter block (printed with every result)."""
    lines = ['Scene parameters (Examples/experiments/scenes.py):',
             '  ball radius sigma = %g (lengths in sigma), circle radius = %g sigma, '
             'translation speed = %g sigma/period' % (BALL_RADIUS, CIRCLE_RADIUS,
                                                        TRANSLATION_SPEED),
             '  mesh = Flying Edges contour of frame 0 on the field grid (mesh resolution = grid)']
    cfgs = cfgs or [scene_config(n) for n in (names or SCENES)]
    for cfg in cfgs:
        warp = SCENES[cfg['name']].get('warp')
        c, r, w = particles('rotation' if warp else cfg['name'])
        src = make_source(cfg['name'], cfg['frames'], cfg['revolutions'])
        bounds, dims, h = grid_geometry(src, cfg['grid'])
        unit = 'periods' if cfg['name'] in ('translation', 'nonrigid') else 'revolutions'
        lines.append('  %s (%s, paper %s): %g %s x %d frames/%s, grid %dx%dx%d '
                     '(h = %.4f sigma), threshold T = %g' % (
                         cfg['name'], cfg['title'], cfg['paper'], cfg['revolutions'], unit,
                         cfg['frames'], unit[:-1], dims[0], dims[1], dims[2], h,
                         src.GetSuggestedThreshold()))
        if warp:
            lines.append('      the rotation scene\'s balls at t = 0 under A(t) = [[1 + a sin 2pi t, '
                         'b sin 4pi t, 0], [0, 1, 0], [0, 0, 1 - c sin 2pi t]], a = %g, b = %g, '
                         'c = %g' % (warp['stretch'], warp['shear'], warp['squeeze']))
        for i in range(len(r)):
            lines.append('      ball %d: centre (%.3f, %.3f, %.3f), radius %.2f, weight %.2f'
                         % (i, c[i, 0], c[i, 1], c[i, 2], r[i], w[i]))
    lines.append('  tracker defaults: ' + ', '.join('%s=%s' % kv for kv in
                                                    TRACKER_DEFAULTS.items()))
    return '\n'.join(lines)


if __name__ == '__main__':
    print(describe())
