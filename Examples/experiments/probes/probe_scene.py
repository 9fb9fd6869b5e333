"""The set-up the fluid probes share: one SPH scene (the committed 'tiny' one, or a cached scene
in out/fluids) on experiment 9's field with the container's bounds, its particles labelled as
experiment 9 labels them, and a vtkSurfaceTracker with the defaults or the given properties,
started on the first frame."""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, 'Examples', 'fluids'))
import fluid  # noqa: E402
import particle_series  # noqa: E402


class ProbeScene:
    def __init__(self, scene, until=None, properties=()):
        """properties: 'NAME=VALUE' strings, each a vtkSurfaceTracker property (Python literal)."""
        from vtkmodules.vtkCommonCore import vtkSMPTools
        from surfacetracking import vtkSurfaceTracker
        vtkSMPTools.SetBackend('Sequential')
        self.pvd = fluid.TINY_PVD if scene == 'tiny' else os.path.join(
            ROOT, 'out', 'fluids', scene, 'particles.pvd')
        self.info = fluid.scene_info(self.pvd)
        self.source = particle_series.ParticleSeries(self.pvd)
        times = np.array(self.source.times)
        self.times = times if until is None else times[times <= until + 1e-9]
        self.field = fluid.make_field(self.source, self.info, 'container')
        self.field.UpdateTimeStep(self.times[0])
        self.h = min(self.field.GetOutput().GetSpacing())
        self.support = fluid.KERNEL_RADIUS * self.info['particle_radius']
        x0 = fluid.numpy_of(self.source.frame(0).GetPoints().GetData()).astype(np.float64)
        self.labels = fluid.labels_of(x0, fluid.LABEL_BANDS.get(scene, fluid.LABEL_BAND))
        self.n_labels = int(self.labels.max() - self.labels.min() + 1)
        self.tracker = vtkSurfaceTracker()
        self.tracker.SetInputConnection(self.field.GetOutputPort())
        self.tracker.SetSurfaceData(fluid.labelled_mesh(self.field.GetOutput(), self.particles(0)))
        for s in properties:
            name, value = s.split('=', 1)
            getattr(self.tracker, 'Set' + name)(eval(value))
        self.tracker.UpdateTimeStep(self.times[0])

    def particles(self, k):
        """Frame k's particles with their labels (fluid.Particles)."""
        return fluid.Particles(self.source.frame(k), self.labels, self.n_labels)
