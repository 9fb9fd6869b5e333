"""Probe (not part of run_all): rigid completion on the fused rotation with the metaball polynomial
continued past r = 1 ("smooth": no support kink; the same field wherever every r < 1, which holds
on the whole surface) or with the kernel's cut-off ("kink": the experiments' field).

    [FRAMES=240] [CT=0.3] python3 nokink.py GRID REVOLUTIONS smooth|kink [FAIRING]
"""
import sys, time
sys.path.insert(0, __import__('os').path.join(__import__('os').path.dirname(__import__('os').path.abspath(__file__)), '..'))
import numpy as np, scenes, warped, runner
from vtkmodules.util.numpy_support import vtk_to_numpy
grid = int(sys.argv[1]); rev = float(sys.argv[2]); kink = sys.argv[3] == 'kink'
fair = int(sys.argv[4]) if len(sys.argv) > 4 else 10
import os
cfg = scenes.scene_config('fused_rotation', grid=grid, revolutions=rev, frames=int(os.environ.get('FRAMES', 120)))
pipe = scenes.Pipeline(cfg, 'rigid', dict(FairingIterations=fair, CompletionThreshold=float(os.environ.get('CT', 0.3))))
src = pipe.source
T = src.GetSuggestedThreshold()
class S:
    def times(self): return pipe.times()
    def field(self, x, y, z, t):
        src.UpdateTimeStep(t)
        c = vtk_to_numpy(src.GetOutput().GetPoints().GetData())
        f = np.full(x.shape, -T)
        for ci in c:
            r2 = (x - ci[0])**2 + (y - ci[1])**2 + (z - ci[2])**2
            f += (np.where(r2 < 1, (1 - np.minimum(r2, 1))**3, 0.0) if kink else (1 - r2)**3)
        return f
fld = warped.WarpedField(S()); fld.SetModelBounds(pipe.bounds); fld.SetSampleDimensions(pipe.dims)
tr = pipe.tracker; tr.SetInputConnection(fld.GetOutputPort())
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.util.numpy_support import numpy_to_vtk
times = pipe.times(); tr.UpdateTimeStep(times[0])
p0 = vtk_to_numpy(tr.GetOutput().GetPoints().GetData()).astype(float).copy()
init = vtkPoints(); init.SetDataTypeToDouble(); init.SetData(numpy_to_vtk(p0, deep=1)); moved = vtkPoints()
errs = []
for t in times[1:]:
    tr.UpdateTimeStep(t); p = vtk_to_numpy(tr.GetOutput().GetPoints().GetData())
    src.TransformPoints(t, init, moved); errs.append(100 * np.linalg.norm(p - vtk_to_numpy(moved.GetData()), axis=1).mean())
print('fused grid %d rev %g %s fairing %d: n %d mean %.3f end %.3f' % (grid, rev, 'kink' if kink else 'smooth', fair, len(p0), np.mean(errs), errs[-1]), flush=True)
