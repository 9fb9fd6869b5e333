#!/usr/bin/env python3
"""MD5 of the tracked meshes (points and every point, cell and field array) for a set of
scenes and methods: the check that a clean-up changes no result.

    PYTHONPATH=build/lib/python3.11/site-packages /usr/bin/python3 \
        Testing/Tools/result_checksums.py --build build > before.txt
    ... change, rebuild ...
    ... same command > after.txt; diff before.txt after.txt

Each line is `scene method frame what md5`; the meshes come from `surftrack --scene`
(12 steps by default, every frame), so the whole chain (contour, projection, velocity,
fairing, output arrays) is covered.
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


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--build", default="build", help="build folder with bin/surftrack")
    p.add_argument("--scenes", default="rotation,screw,translation")
    p.add_argument("--methods", default="normal,total,curvature,rigid")
    p.add_argument("--steps", type=int, default=12)
    p.add_argument("--grid", type=int, default=48)
    p.add_argument("--frames-per-revolution", type=int, default=120)
    p.add_argument("--threads", type=int, default=1)
    a = p.parse_args()
    exe = os.path.join(a.build, "bin", "surftrack")
    with tempfile.TemporaryDirectory() as tmp:
        for scene in a.scenes.split(","):
            out = os.path.join(tmp, scene)
            revolutions = a.steps / a.frames_per_revolution
            cmd = [exe, "--scene", scene, "--method", a.methods, "--grid", str(a.grid),
                   "--frames-per-revolution", str(a.frames_per_revolution),
                   "--revolutions", repr(revolutions), "--threads", str(a.threads),
                   "--quiet", "-o", out]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            for method in a.methods.split(","):
                folder = os.path.join(out, method)
                frames = sorted(f for f in os.listdir(folder) if f.endswith(".vtp"))
                for f in (frames[0], frames[len(frames) // 2], frames[-1]):
                    for line in mesh_lines(os.path.join(folder, f), f"{scene} {method} {f}"):
                        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
