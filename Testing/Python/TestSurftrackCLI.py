"""Tests of the surftrack command-line program (Examples/surftrack.cxx), run as a subprocess.

The input series is the TRANSLATION scene (12 frames per revolution, one revolution: 13 frames)
sampled on 32^3 points and written as .vti files with a .pvd collection.

Run: SURFTRACK_EXE=<build>/bin/surftrack SURFACETRACKING_TEST_OUTPUT=<scratch folder> \
     PYTHONPATH=<build>/lib/python3.11/site-packages /usr/bin/python3 TestSurftrackCLI.py
"""
import csv
import hashlib
import os
import shutil
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import (
    vtkXMLImageDataWriter,
    vtkXMLPolyDataReader,
    vtkXMLPolyDataWriter,
)

from surfacetracking import vtkMetaballField, vtkPaperSceneSource

EXE = os.environ["SURFTRACK_EXE"]
GRID = 32
TRACKER_ARRAYS = ("Velocity", "NormalSpeed", "Residual", "Determinacy", "SurfaceDistance",
                  "FairingDisplacement", "Displacement", "Status")
OPTIONS = ("--surface", "--scene", "--revolutions", "--frames-per-revolution", "--grid",
           "--method", "--formula", "--iso", "--level-set-weight", "--total-velocity-weight",
           "--curvature-weight", "--singular-threshold", "--fairing-iterations",
           "--fairing-stiffness", "--adaptive-stiffness", "--start-time", "--end-time",
           "--array", "--every", "--threads", "--quiet", "-o", "--output", "--help")


def write_collection(pvd, entries):
    """A .pvd listing (time, file name relative to the .pvd) entries."""
    with open(pvd, "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n'
                "  <Collection>\n")
        for t, name in entries:
            f.write(f'    <DataSet timestep="{t!r}" part="0" file="{name}"/>\n')
        f.write("  </Collection>\n</VTKFile>\n")


def write_series(folder, name="field"):
    """The translation scene as folder/name.pvd + folder/name_KKK.vti: (pvd, frames, times)."""
    os.makedirs(folder, exist_ok=True)
    scene = vtkPaperSceneSource()
    scene.SetSceneToTranslation()
    scene.SetFramesPerRevolution(12)
    scene.SetRevolutions(1)
    field = vtkMetaballField()
    bounds = [0.0] * 6
    scene.GetSuggestedBounds(bounds)
    field.SetModelBounds(bounds)
    field.SetThreshold(scene.GetSuggestedThreshold())
    field.SetSampleDimensions(GRID, GRID, GRID)
    field.SetInputConnection(scene.GetOutputPort())
    field.UpdateInformation()
    times = list(field.GetOutputInformation(0).Get(SDDP.TIME_STEPS()))
    frames = []
    for k, t in enumerate(times):
        field.UpdateTimeStep(t)
        image = vtkImageData()
        image.ShallowCopy(field.GetOutput())
        frames.append(os.path.join(folder, f"{name}_{k:03d}.vti"))
        writer = vtkXMLImageDataWriter()
        writer.SetInputData(image)
        writer.SetFileName(frames[-1])
        # Appended data is unreadable by this VTK (9.2) with Debian 12's patched expat.
        writer.SetDataModeToBinary()
        assert writer.Write() == 1
    pvd = os.path.join(folder, name + ".pvd")
    write_collection(pvd, [(t, os.path.basename(f)) for t, f in zip(times, frames)])
    return pvd, frames, times


def run(*args):
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, timeout=120)


def read_mesh(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def collection_files(pvd):
    """(timestep, file) of each DataSet of a .pvd, paths made absolute."""
    root = ET.parse(pvd).getroot()
    folder = os.path.dirname(pvd)
    return [(float(d.get("timestep")), os.path.join(folder, d.get("file")))
            for d in root.iter("DataSet")]


def digest(paths):
    return {p: hashlib.sha256(open(p, "rb").read()).hexdigest() for p in paths}


class TestSurftrackCLI(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        scratch = os.environ.get("SURFACETRACKING_TEST_OUTPUT") or tempfile.gettempdir()
        os.makedirs(scratch, exist_ok=True)
        cls.root = tempfile.mkdtemp(prefix="TestSurftrackCLI-", dir=scratch)
        cls.pvd, cls.frames, cls.times = write_series(os.path.join(cls.root, "series"))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.root, ignore_errors=True)

    def folder(self, name):
        return os.path.join(self.root, name)

    def assertFails(self, result, status, *fragments):
        """Exit status `status` (None: any non-zero) and one 'surftrack: error:' line on stderr."""
        if status is None:
            self.assertNotEqual(result.returncode, 0, result.stderr)
        else:
            self.assertEqual(result.returncode, status, result.stderr)
        errors = [line for line in result.stderr.splitlines()
                  if line.startswith("surftrack: error: ")]
        self.assertEqual(len(errors), 1, result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, errors[0])

    def test_help_lists_every_option(self):
        result = run("--help")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("usage: surftrack", result.stdout)
        for option in OPTIONS:
            self.assertIn(option, result.stdout)
        self.assertEqual(run("-h").stdout, result.stdout)

    def test_series_writes_every_frame(self):
        out = self.folder("series-out")
        result = run(self.pvd, "-o", out, "--threads", 2)
        self.assertEqual(result.returncode, 0, result.stderr)
        written = collection_files(os.path.join(out, "tracked.pvd"))
        self.assertEqual(len(written), len(self.times))
        self.assertEqual([t for t, _ in written], self.times)
        vtp = sorted(f for f in os.listdir(out) if f.endswith(".vtp"))
        self.assertEqual(len(vtp), len(self.times))
        first = read_mesh(written[0][1]).GetNumberOfPoints()
        self.assertGreater(first, 100)
        for _, path in written:
            mesh = read_mesh(path)
            self.assertEqual(mesh.GetNumberOfPoints(), first, path)
            self.assertGreater(mesh.GetNumberOfPolys(), 0, path)
            for name in TRACKER_ARRAYS:
                self.assertIsNotNone(mesh.GetPointData().GetArray(name), f"{name} in {path}")
        self.assertIn(str(first), result.stdout)
        self.assertIn("tracked.pvd", result.stdout)
        self.assertFalse(os.path.exists(os.path.join(out, "summary.csv")))

    def test_every_writes_fewer_frames_and_the_last(self):
        out = self.folder("every-out")
        # 12 frames (indices 0 .. 11): every 4th is 0, 4, 8, and the last, 11.
        result = run(self.pvd, "-o", out, "--every", 4, "--end-time", self.times[11], "--quiet")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stderr, "")
        written = collection_files(os.path.join(out, "tracked.pvd"))
        self.assertEqual([t for t, _ in written], [self.times[k] for k in (0, 4, 8, 11)])
        self.assertEqual(sorted(f for f in os.listdir(out) if f.endswith(".vtp")),
                         [f"tracked_{k:05d}.vtp" for k in (0, 4, 8, 11)])
        for _, path in written:
            self.assertTrue(os.path.isfile(path), path)

    def test_initial_surface_arrays_ride_along(self):
        out = self.folder("surface-out")
        first = self.folder("surface-first")
        result = run(self.pvd, "-o", first, "--end-time", 0, "--quiet")
        self.assertEqual(result.returncode, 0, result.stderr)
        mesh = read_mesh(os.path.join(first, "tracked_00000.vtp"))
        label = vtkIntArray()
        label.SetName("Label")
        for i in range(mesh.GetNumberOfPoints()):
            label.InsertNextValue(i)
        mesh.GetPointData().AddArray(label)
        initial = os.path.join(first, "initial.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(mesh)
        writer.SetFileName(initial)
        writer.SetDataModeToBinary()
        self.assertEqual(writer.Write(), 1)
        result = run(self.pvd, "--surface", initial, "-o", out, "--end-time", self.times[3],
                     "--method", "total", "--quiet")
        self.assertEqual(result.returncode, 0, result.stderr)
        last = read_mesh(os.path.join(out, "tracked_00003.vtp"))
        self.assertEqual(last.GetNumberOfPoints(), mesh.GetNumberOfPoints())
        self.assertIsNotNone(last.GetPointData().GetArray("Label"))
        self.assertFails(run(self.pvd, "--surface", self.folder("none.vtp"), "-o", out), 1,
                         "none.vtp")

    def test_scene_methods_errors(self):
        out = self.folder("scene-out")
        result = run("--scene", "translation", "--grid", GRID, "--frames-per-revolution", 24,
                     "--revolutions", 0.5, "--method", "normal,total,curvature", "-o", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "summary.csv")) as f:
            rows = {row["method"]: row for row in csv.DictReader(f)}
        self.assertEqual(sorted(rows), ["curvature", "normal", "total"])
        error = {m: float(r["mean_over_frames_pct"]) for m, r in rows.items()}
        for method, row in rows.items():
            self.assertEqual(int(row["frames"]), 13)
            self.assertGreater(int(row["vertices"]), 100)
            self.assertGreater(float(row["ms_per_step"]), 0.0)
            self.assertGreaterEqual(float(row["max_error_pct"]), float(row["mean_error_pct"]))
            mesh = read_mesh(os.path.join(out, method, "tracked_00012.vtp"))
            self.assertIsNotNone(mesh.GetPointData().GetArray("ExactPositionError"))
        self.assertLess(error["total"], 1.0)
        self.assertLess(error["curvature"], 1.0)
        self.assertGreater(error["normal"], 3.0 * max(error["total"], error["curvature"]))
        self.assertIn("of the ball radius", result.stdout)

    def test_bad_usage_exits_2(self):
        for args in (("--no-such-option",), (self.pvd, "--every"), (self.pvd, "--every", 0),
                     (self.pvd, "--iso", "abc"), (self.pvd, "--method", "normal,bogus"),
                     ("--scene", "spiral"), (), (self.pvd, "--scene", "orbit"),
                     (self.pvd, "--grid", 16)):
            with self.subTest(args=args):
                self.assertFails(run(*args, "-o", self.folder("bad-out")), 2)
        self.assertFails(run("--no-such-option"), 2, "--no-such-option")

    def test_missing_series_exits_1(self):
        missing = self.folder("no-such.pvd")
        self.assertFails(run(missing, "-o", self.folder("missing-out")), 1, "no-such.pvd")

    def test_missing_frame_exits_1(self):
        folder = self.folder("missing-frame")
        os.makedirs(folder)
        for f in self.frames[:3]:
            shutil.copy(f, folder)
        names = [os.path.basename(f) for f in self.frames[:3]] + ["gone_003.vti"]
        pvd = os.path.join(folder, "field.pvd")
        write_collection(pvd, list(zip(self.times, names)))
        self.assertFails(run(pvd, "-o", self.folder("missing-frame-out")), 1, "gone_003.vti")

    def test_truncated_frame_exits_1(self):
        for position in (0, 2):  # the first frame (read for the grid) and one met mid-run
            with self.subTest(position=position):
                folder = self.folder(f"truncated-{position}")
                os.makedirs(folder)
                names = []
                for k, f in enumerate(self.frames[:4]):
                    names.append(os.path.basename(f))
                    with open(f, "rb") as src, open(os.path.join(folder, names[-1]), "wb") as dst:
                        dst.write(src.read(100) if k == position else src.read())
                pvd = os.path.join(folder, "field.pvd")
                write_collection(pvd, list(zip(self.times, names)))
                self.assertFails(run(pvd, "-o", os.path.join(folder, "out")), 1, names[position])

    def test_frame_that_is_not_image_data_exits_1(self):
        folder = self.folder("not-image")
        os.makedirs(folder)
        sphere = vtkSphereSource()
        writer = vtkXMLPolyDataWriter()
        writer.SetInputConnection(sphere.GetOutputPort())
        writer.SetFileName(os.path.join(folder, "field_000.vti"))
        self.assertEqual(writer.Write(), 1)
        shutil.copy(self.frames[1], folder)
        pvd = os.path.join(folder, "field.pvd")
        write_collection(pvd, list(zip(self.times, ["field_000.vti", "field_001.vti"])))
        self.assertFails(run(pvd, "-o", os.path.join(folder, "out")), 1, "field_000.vti")

    def test_text_file_as_series_fails(self):
        text = self.folder("notes.txt")
        with open(text, "w") as f:
            f.write("these are not the frames you are looking for\n")
        self.assertFails(run(text, "-o", self.folder("text-out")), None, "notes.txt")

    def test_empty_collection_exits_1(self):
        pvd = self.folder("empty.pvd")
        write_collection(pvd, [])
        self.assertFails(run(pvd, "-o", self.folder("empty-out")), 1, "no datasets")

    def test_output_in_input_folder_keeps_inputs(self):
        # Output next to the inputs: nothing clashes, so it runs, and the inputs are untouched.
        folder = self.folder("in-place")
        shutil.copytree(os.path.dirname(self.pvd), folder)
        pvd = os.path.join(folder, os.path.basename(self.pvd))
        inputs = [pvd] + [os.path.join(folder, os.path.basename(f)) for f in self.frames]
        before = digest(inputs)
        result = run(pvd, "-o", folder, "--every", 6, "--quiet")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(os.path.isfile(os.path.join(folder, "tracked.pvd")))
        self.assertEqual(digest(inputs), before)

        # A series named tracked.pvd would be overwritten by the output: refused.
        clash = self.folder("clash")
        clash_pvd = os.path.join(clash, "tracked.pvd")
        os.makedirs(clash)
        for f in self.frames:
            shutil.copy(f, clash)
        write_collection(clash_pvd, [(t, os.path.basename(f))
                                     for t, f in zip(self.times, self.frames)])
        inputs = [clash_pvd] + [os.path.join(clash, os.path.basename(f)) for f in self.frames]
        before = digest(inputs)
        for out in (clash, os.path.join(clash, ".")):
            with self.subTest(out=out):
                self.assertFails(run(clash_pvd, "-o", out), 2, "overwrite")
                self.assertEqual(digest(inputs), before)
                self.assertEqual(sorted(os.listdir(clash)), sorted(map(os.path.basename, inputs)))


if __name__ == "__main__":
    unittest.main()
