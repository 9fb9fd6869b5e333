#!/usr/bin/env python3
"""MD5 of the tracked meshes (points and every point, cell and field array) for a set of
scenes and methods: the check that a clean-up changes no result.

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 \
        Testing/Tools/result_checksums.py --build build > before.txt
    ... change, rebuild ...
    ... same command > after.txt; diff before.txt after.txt

Each line is `scene method frame what md5`; the meshes come from `surftrack --scene`
(12 steps by default, every frame), so the whole chain (contour, projection, velocity,
fairing, output arrays) is covered. `--variants` adds runs with non-default parameters
(VARIANTS below: the other curvature formula, adaptive stiffness, other fairing, weights,
thresholds, radius, damping and iso value, two threads) after the default lines, which stay
the same, so an old baseline still compares line for line.
"""
import argparse
import hashlib
import os
import subprocess
import sys
import tempfile

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def digest(array):
    a = vtk_to_numpy(array) if array is not None else None
    return hashlib.md5(a.tobytes()).hexdigest() if a is not None else "-"


def mesh_lines(path, prefix):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    mesh = reader.GetOutput()
    yield f"{prefix} points {digest(mesh.GetPoints().GetData())}"
    polys = mesh.GetPolys()
    yield f"{prefix} cells {digest(polys.GetConnectivityArray())}"
    for kind, data in (("point", mesh.GetPointData()), ("cell", mesh.GetCellData()),
                       ("field", mesh.GetFieldData())):
        for i in range(data.GetNumberOfArrays()):
            arr = data.GetAbstractArray(i)
            yield f"{prefix} {kind}:{arr.GetName()} {digest(arr)}"


# name, scene, methods, surftrack options: every parameter off its default at least once.
VARIANTS = [
    ("belyaev-adaptive", "rotation", "normal,total,curvature,rigid",
     ["--formula", "belyaev", "--adaptive-stiffness", "--fairing-iterations", "3"]),
    ("unfaired-2threads", "fused", "curvature,rigid",
     ["--fairing-iterations", "0", "--threads", "2"]),
    ("rigid-parameters", "orbit", "rigid,total",
     ["--neighbourhood-radius", "0.8", "--completion-threshold", "0.1", "--rigid-damping", "0.01",
      "--singular-threshold", "0.01"]),
    ("weights-iso", "screw", "curvature,rigid",
     ["--total-velocity-weight", "0.5", "--curvature-weight", "2", "--level-set-weight", "0.7",
      "--fairing-stiffness", "0.3", "--iso", "0.01"]),
    ("band-2threads", "fused", "band", ["--fairing-iterations", "3", "--threads", "2"]),
]


def track(exe, out, scene, methods, grid, frames_per_revolution, steps, extra):
    """Runs surftrack on a scene; yields (method, its .vtp files: first, middle, last)."""
    cmd = [exe, "--scene", scene, "--method", methods, "--grid", str(grid),
           "--frames-per-revolution", str(frames_per_revolution),
           "--revolutions", repr(steps / frames_per_revolution), "--quiet", "-o", out] + extra
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    names = methods.split(",")
    for method in names:
        # surftrack writes one method's frames into the folder itself, several into subfolders
        folder = os.path.join(out, method) if len(names) > 1 else out
        frames = sorted(f for f in os.listdir(folder) if f.endswith(".vtp"))
        yield method, [os.path.join(folder, f) for f in (frames[0], frames[len(frames) // 2],
                                                          frames[-1])]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--build", default="build", help="build folder with bin/surftrack")
    p.add_argument("--scenes", default="rotation,screw,translation")
    p.add_argument("--methods", default="normal,total,curvature,rigid,band")
    p.add_argument("--steps", type=int, default=12)
    p.add_argument("--grid", type=int, default=48)
    p.add_argument("--frames-per-revolution", type=int, default=120)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--variants", action="store_true",
                   help="also the runs with non-default parameters (VARIANTS)")
    p.add_argument("--extra", default="",
                   help="more surftrack options for every run, e.g. --extra=--no-topology-change")
    a = p.parse_args()
    exe = os.path.join(a.build, "bin", "surftrack")
    with tempfile.TemporaryDirectory() as tmp:
        for scene in a.scenes.split(","):
            runs = track(exe, os.path.join(tmp, scene), scene, a.methods, a.grid,
                         a.frames_per_revolution, a.steps,
                         ["--threads", str(a.threads)] + a.extra.split())
            for method, files in runs:
                for f in files:
                    for line in mesh_lines(f, f"{scene} {method} {os.path.basename(f)}"):
                        print(line)
        for name, scene, methods, extra in VARIANTS if a.variants else []:
            runs = track(exe, os.path.join(tmp, name), scene, methods, 40, 60, 12,
                         extra + a.extra.split())
            for method, files in runs:
                for f in files:
                    for line in mesh_lines(f, f"{name}:{scene} {method} {os.path.basename(f)}"):
                        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
