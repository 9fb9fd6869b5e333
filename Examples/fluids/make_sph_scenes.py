#!/usr/bin/python3
"""Fluid scenes from a real SPH solver (SPlisHSPlasH, PyPI `pysplishsplash`, MIT), for the surface
tracker's fluid experiment (Examples/experiments/exp9_fluid.py) and for ParaView.

    /usr/bin/python3 Examples/fluids/make_sph_scenes.py [--scenes dambreak,steps,drop]
        [--cache out/fluids] [--venv out/fluids/venv] [--force] [--list]

Each scene is written to CACHE/<scene>/: `particles.pvd`, a collection of `particles_NNNN.vtp`
frames (inline binary, zlib-compressed: VTK 9.2's reader of appended data fails with Debian 12's
expat) whose points are the particle positions, sorted by particle id, with point arrays `id`
(int32) and `velocity` (float32, 3 components, m/s) and one vertex cell per particle (so that
ParaView shows them); `scene.json`, the solver's input (the wheel's model folder written as
$VENV/bin/data/models); and `info.json`, the parameters, the particle count, the container box,
the generation time and the size on disk. The solver's own output goes to `solver.log`, which is
kept only when the solver fails. A scene whose
`info.json` matches its current definition is not generated again (`--force` does).

The solver runs in a child process of a virtual environment (`python3 -m venv
--system-site-packages`, created on the first call, then `pip install pysplishsplash==2.19.0`),
with `LD_PRELOAD=libGLdispatch.so.0` (the wheel's bundled GL libraries crash on import otherwise)
and `nice`. Nothing else needs the solver: the tests use the committed tiny scenes
(Testing/Data/Fluids/tiny and tinydrop, made with `--scenes tiny,tinydrop --cache
Testing/Data/Fluids`).

Units: metres, seconds; gravity -9.81 m/s^2 along -z. DFSPH with a fixed 1 ms time step, wall
boundaries by volume maps (Bender et al. 2019), particle radius r = 1 cm (spacing 2 cm; the tiny
scene too), 25 frames per second.
"""
import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SOLVER = 'pysplishsplash==2.19.0'
GL_PRELOAD = '/lib/x86_64-linux-gnu/libGLdispatch.so.0'

PARTICLE_RADIUS = 0.01  # r, metres (particle spacing 2r)
FPS = 25
TIME_STEP = 0.001       # fixed DFSPH step, s (CFL ~0.4 at 3 m/s); a scene may set its own


def _box(lo, hi):
    return dict(lo=list(lo), hi=list(hi))


# Every scene: container box (closed, walls), fluid boxes, fluid spheres, solid boxes inside the
# container (obstacles), viscosity, duration. Boxes are (lo, hi) corners in metres.
SCENES = {
    'dambreak': dict(
        title='dam break in a closed box (walls, floor, a splash, drops)',
        container=_box((0.0, 0.0, 0.0), (1.0, 0.3, 0.6)),
        fluid_boxes=[_box((0.0, 0.0, 0.0), (0.4, 0.3, 0.5))],
        viscosity=dict(method='standard', value=0.01), duration=3.0),
    'steps': dict(
        title='a viscous fluid released on the top of four steps flows down them '
              '(the paper\'s Fig. 10 situation)',
        container=_box((0.0, 0.0, 0.0), (2.0, 0.4, 1.1)),
        # four steps down along +x, 0.48 m high, then 0.12 m lower every 0.3 m; solids touch
        # the container's walls and each other without overlapping (a boundary volume counted
        # twice makes the solver explode)
        solids=[_box((0.0, 0.0, 0.0), (0.5, 0.4, 0.48)),
                _box((0.5, 0.0, 0.0), (0.8, 0.4, 0.36)),
                _box((0.8, 0.0, 0.0), (1.1, 0.4, 0.24)),
                _box((1.1, 0.0, 0.0), (1.4, 0.4, 0.12))],
        fluid_boxes=[_box((0.0, 0.0, 0.48), (0.46, 0.4, 0.86))],
        # explicit viscosity 0.05 m^2/s (honey-like; its stability limit is about 4 ms here),
        # a 2 ms step: [Weiler et al. 2018]'s implicit viscosity took too long on 2 shared cores
        viscosity=dict(method='standard', value=0.05), duration=3.0, time_step=0.002),
    'drop': dict(
        title='a drop falling into a pool',
        container=_box((0.0, 0.0, 0.0), (0.5, 0.5, 0.5)),
        fluid_boxes=[_box((0.0, 0.0, 0.0), (0.5, 0.5, 0.2))],
        fluid_spheres=[dict(centre=[0.25, 0.25, 0.38], radius=0.07, velocity=[0.0, 0.0, -0.5])],
        viscosity=dict(method='standard', value=0.01), duration=2.0),
    # The CI scene: a few hundred particles, one second (committed under Testing/Data/Fluids).
    'tiny': dict(
        title='tiny dam break (tests)',
        container=_box((0.0, 0.0, 0.0), (0.4, 0.16, 0.3)),
        fluid_boxes=[_box((0.0, 0.0, 0.0), (0.2, 0.16, 0.2))],
        viscosity=dict(method='standard', value=0.01), duration=1.0),
    # The CI drop: a 5 cm drop falling into a 12 cm deep pool (topology change's test scene,
    # committed under Testing/Data/Fluids).
    'tinydrop': dict(
        title='tiny drop falling into a pool (tests)',
        container=_box((0.0, 0.0, 0.0), (0.24, 0.24, 0.3)),
        fluid_boxes=[_box((0.0, 0.0, 0.0), (0.24, 0.24, 0.12))],
        fluid_spheres=[dict(centre=[0.12, 0.12, 0.22], radius=0.05, velocity=[0.0, 0.0, -0.5])],
        viscosity=dict(method='standard', value=0.01), duration=0.4),
}
DEFAULT_SCENES = ['dambreak', 'steps', 'drop']


# --- the solver's scene (JSON) -----------------------------------------------------------------
def _wall(models, box, invert, resolution):
    lo, hi = np.array(box['lo']), np.array(box['hi'])
    return dict(geometryFile=os.path.join(models, 'UnitBox.obj'),
                translation=((lo + hi) / 2).tolist(), scale=(hi - lo).tolist(),
                rotationAxis=[1, 0, 0], rotationAngle=0, isDynamic=False, isWall=bool(invert),
                mapInvert=bool(invert), mapThickness=0.0, mapResolution=resolution)


def _resolution(box, cell=0.025):
    """Volume-map resolution: about one cell per 2.5 cm (boxes need no finer map)."""
    return [max(8, int(np.ceil((h - l) / cell))) for l, h in zip(box['lo'], box['hi'])]


def solver_scene(spec, models):
    """The SPlisHSPlasH scene JSON of `spec`."""
    visc = spec['viscosity']
    material = dict(id='Fluid', density0=1000)
    if visc['method'] == 'standard':  # explicit XSPH-like viscosity
        material.update(viscosityMethod=1, viscosity=visc['value'])
    else:  # implicit, for viscous fluids [Weiler et al. 2018]
        material.update(viscosityMethod=6, viscosity=visc['value'], viscosityBoundary=visc['value'],
                        viscoMaxIter=200, viscoMaxError=0.05)
    bodies = [_wall(models, spec['container'], True, _resolution(spec['container']))]
    bodies += [_wall(models, b, False, _resolution(b)) for b in spec.get('solids', [])]
    # The solver fills a block with particles of spacing 2r, the first 2r inside it. A block
    # touching a wall must keep 2r more from it (particles 2r from a volume-map wall start
    # with a pressure that blows the fluid apart at 10 m/s): every block is shrunk by 2r.
    gap = 2.0 * PARTICLE_RADIUS
    blocks = [dict(denseMode=0, start=[v + gap for v in b['lo']], end=[v - gap for v in b['hi']])
              for b in spec.get('fluid_boxes', [])]
    fluid_models = []
    for s in spec.get('fluid_spheres', []):
        fluid_models.append(dict(particleFile=os.path.join(models, 'sphere.obj'),
                                 translation=s['centre'], scale=[s['radius']] * 3,
                                 initialVelocity=s.get('velocity', [0.0, 0.0, 0.0])))
    cfg = dict(particleRadius=PARTICLE_RADIUS, numberOfStepsPerRenderUpdate=1, simulationMethod=4,
               gravitation=[0.0, 0.0, -9.81], timeStepSize=time_step(spec), cflMethod=0,
               boundaryHandlingMethod=2, enableZSort=False, stopAt=spec['duration'],
               DFSPH=dict(minIterations=2, maxIterations=100, maxError=0.05,
                          maxIterationsV=100, maxErrorV=0.1, enableDivergenceSolver=True))
    scene = dict(Configuration=cfg, Materials=[material], RigidBodies=bodies)
    if blocks:
        scene['FluidBlocks'] = blocks
    if fluid_models:
        scene['FluidModels'] = fluid_models
    return scene


VENV_MODELS = '$VENV/bin/data/models'  # where the wheel's models are, in the saved scene.json


def time_step(spec):
    return spec.get('time_step', TIME_STEP)


def spec_hash(name):
    """Of everything that makes the scene's data: its solver input, frame rate, solver version."""
    text = json.dumps(dict(scene=solver_scene(SCENES[name], 'MODELS'), fps=FPS, solver=SOLVER),
                      sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


# --- the child: run the solver, keep every frame ----------------------------------------------
def simulate(scene_file, npz, duration, dt):
    """Runs in the virtual environment: the scene to `npz` (times, ids, positions, velocities
    per frame, sorted by particle id)."""
    import pysplishsplash as sph
    base = sph.Exec.SimulatorBase()
    base.init(useGui=False, sceneFile=os.path.abspath(scene_file),
              outputDir=os.path.join(os.path.dirname(npz), 'solver_output'), stopAt=duration,
              initialPause=False, useCache=False)
    base.initSimulation()
    fluid = sph.Simulation.getCurrent().getFluidModel(0)
    n = fluid.numActiveParticles()
    per_frame = int(round(1.0 / (FPS * dt)))
    frames = int(round(duration * FPS))
    ids = np.empty((frames + 1, n), dtype=np.int32)
    pos = np.empty((frames + 1, n, 3), dtype=np.float32)
    vel = np.empty((frames + 1, n, 3), dtype=np.float32)
    state = dict(step=0, frame=0)
    started = time.time()

    def keep():
        k = state['frame']
        if k > frames:
            return
        if fluid.numActiveParticles() != n:
            raise RuntimeError('the particle count changed')
        i = np.array([fluid.getParticleId(j) for j in range(n)], dtype=np.int64)
        order = np.argsort(i)
        ids[k] = i[order]
        pos[k] = np.array([fluid.getPosition(j) for j in range(n)])[order]
        vel[k] = np.array([fluid.getVelocity(j) for j in range(n)])[order]
        state['frame'] = k + 1
        if k % 5 == 0:
            print('  t = %.2f s, %d particles, %.0f s' % (k / FPS, n, time.time() - started),
                  flush=True)

    def step():
        state['step'] += 1
        if state['step'] % per_frame == 0:
            keep()

    keep()
    base.setTimeStepCB(step)
    base.runSimulation()
    base.cleanup()
    if state['frame'] != frames + 1:
        raise RuntimeError('%d of %d frames' % (state['frame'], frames + 1))
    np.savez(npz, times=np.arange(frames + 1) / FPS, ids=ids, pos=pos, vel=vel)


# --- the parent: environment, frames to .vtp/.pvd ---------------------------------------------
def ensure_venv(venv):
    python = os.path.join(venv, 'bin', 'python')
    models = os.path.join(venv, 'bin', 'data', 'models')
    if not os.path.isfile(os.path.join(models, 'UnitBox.obj')):
        print('creating %s with %s (once)' % (venv, SOLVER), flush=True)
        subprocess.run(['/usr/bin/python3', '-m', 'venv', '--system-site-packages', venv],
                       check=True)
        subprocess.run([python, '-m', 'pip', 'install', '--quiet', SOLVER], check=True)
    return python, models


def write_vtp(path, ids, pos, vel):
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
    from vtkmodules.util.numpy_support import numpy_to_vtk
    poly = vtkPolyData()
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(pos), deep=1))
    poly.SetPoints(points)
    n = len(ids)
    verts = vtkCellArray()
    verts.Use32BitStorage()
    conn = numpy_to_vtk(np.arange(n, dtype=np.int32), deep=1)
    offs = numpy_to_vtk(np.arange(n + 1, dtype=np.int32), deep=1)
    verts.SetData(offs, conn)
    poly.SetVerts(verts)
    for name, values in (('id', ids), ('velocity', vel)):
        a = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
        a.SetName(name)
        poly.GetPointData().AddArray(a)
    w = vtkXMLPolyDataWriter()
    w.SetFileName(path)
    w.SetInputData(poly)
    w.SetDataModeToBinary()
    w.SetCompressorTypeToZLib()
    if not w.Write():
        raise RuntimeError('cannot write ' + path)


def write_pvd(path, entries):
    with open(path, 'w') as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                '  <Collection>\n')
        for t, name in entries:
            f.write('    <DataSet timestep="%.6g" part="0" file="%s"/>\n' % (t, name))
        f.write('  </Collection>\n</VTKFile>\n')


def folder_size(folder):
    return sum(os.path.getsize(os.path.join(folder, f)) for f in os.listdir(folder)
               if os.path.isfile(os.path.join(folder, f)))


def load_info(cache, name):
    """info.json of a generated scene, or None."""
    path = os.path.join(cache, name, 'info.json')
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        return json.load(f)


def is_current(cache, name):
    info = load_info(cache, name)
    return bool(info and info.get('hash') == spec_hash(name) and
                os.path.isfile(os.path.join(cache, name, 'particles.pvd')))


def generate(name, cache, venv, force=False):
    """Generate scene `name` into cache/<name>/ unless it is current; returns its info."""
    folder = os.path.join(cache, name)
    if not force and is_current(cache, name):
        return load_info(cache, name)
    spec = SCENES[name]
    python, models = ensure_venv(venv)
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    scene_file = os.path.join(folder, 'scene.json')
    with open(scene_file, 'w') as f:
        json.dump(solver_scene(spec, models), f, indent=1)
    npz = os.path.join(folder, 'frames.npz')
    print('%s: %s, %g s at %d fps' % (name, spec['title'], spec['duration'], FPS), flush=True)
    started = time.time()
    env = dict(os.environ, LD_PRELOAD=GL_PRELOAD)
    with open(os.path.join(folder, 'solver.log'), 'w') as log:
        child = subprocess.Popen(['nice', python, os.path.abspath(__file__), '--simulate',
                                  scene_file, '--npz', npz, '--duration', str(spec['duration']),
                                  '--dt', repr(time_step(spec))],
                                 env=env, stdout=subprocess.PIPE, stderr=log, text=True)
        for line in child.stdout:  # our progress lines; the solver's own output goes to the log
            if line.startswith('  t = '):
                print('  ' + name + line.rstrip()[1:], flush=True)
            log.write(line)
        if child.wait() != 0:
            raise RuntimeError('the solver failed: see %s' % log.name)
    solve_s = time.time() - started
    data = np.load(npz)
    entries = []
    for k, t in enumerate(data['times']):
        file = 'particles_%04d.vtp' % k
        write_vtp(os.path.join(folder, file), data['ids'][k], data['pos'][k], data['vel'][k])
        entries.append((t, file))
    write_pvd(os.path.join(folder, 'particles.pvd'), entries)
    pos = data['pos']
    os.remove(npz)
    shutil.rmtree(os.path.join(folder, 'solver_output'), ignore_errors=True)
    os.remove(os.path.join(folder, 'solver.log'))  # kept only when the solver fails
    with open(scene_file, 'w') as f:  # the solver's input, without this machine's paths
        json.dump(solver_scene(spec, VENV_MODELS), f, indent=1)
    info = dict(name=name, title=spec['title'], hash=spec_hash(name), solver=SOLVER,
                particle_radius=PARTICLE_RADIUS, fps=FPS, time_step=time_step(spec),
                duration=spec['duration'], frames=len(entries), particles=int(pos.shape[1]),
                container=spec['container']['lo'] + spec['container']['hi'],
                particle_bounds=[float(v) for v in (*pos.reshape(-1, 3).min(0),
                                                    *pos.reshape(-1, 3).max(0))],
                solver_seconds=round(solve_s, 1),
                seconds=round(time.time() - started, 1))
    info['bytes'] = folder_size(folder)
    with open(os.path.join(folder, 'info.json'), 'w') as f:
        json.dump(info, f, indent=1)
    info['bytes'] = folder_size(folder)
    with open(os.path.join(folder, 'info.json'), 'w') as f:
        json.dump(info, f, indent=1)
    return info


def describe(info):
    return ('%s: %d particles, %d frames (%g s at %d fps), %.1f MB, generated in %.0f s '
            '(solver %.0f s)' % (info['name'], info['particles'], info['frames'],
                                 info['duration'], info['fps'], info['bytes'] / 1e6,
                                 info['seconds'], info['solver_seconds']))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--scenes', default=','.join(DEFAULT_SCENES),
                   help='comma-separated, of %s (default %%(default)s)' % ','.join(SCENES))
    p.add_argument('--cache', default=os.path.join(ROOT, 'out', 'fluids'),
                   help='output folder (default %(default)s)')
    p.add_argument('--venv', default=None, help='virtual environment for the solver '
                   '(default: out/fluids/venv in the repository)')
    p.add_argument('--force', action='store_true', help='generate again even when current')
    p.add_argument('--list', action='store_true', help='print the scenes and exit')
    p.add_argument('--simulate', help=argparse.SUPPRESS)
    p.add_argument('--npz', help=argparse.SUPPRESS)
    p.add_argument('--duration', type=float, help=argparse.SUPPRESS)
    p.add_argument('--dt', type=float, default=TIME_STEP, help=argparse.SUPPRESS)
    a = p.parse_args(argv)
    if a.simulate:
        simulate(a.simulate, a.npz, a.duration, a.dt)
        return 0
    if a.list:
        for name, spec in SCENES.items():
            print('%-9s %s, %g s' % (name, spec['title'], spec['duration']))
        return 0
    venv = a.venv or os.path.join(ROOT, 'out', 'fluids', 'venv')
    for name in [s.strip() for s in a.scenes.split(',') if s.strip()]:
        if name not in SCENES:
            sys.exit('unknown scene %r (choose from %s)' % (name, ','.join(SCENES)))
        info = generate(name, a.cache, venv, a.force)
        print(describe(info), '->', os.path.join(a.cache, name, 'particles.pvd'), flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
