"""run_all.py --quick: every experiment runs end to end and writes what it promises (CSV tables,
PNG plots and renderings, report.md, .pvd series whose inline-binary .vtp files read back)."""
import csv
import os
import shutil
import subprocess
import sys
import unittest

import run_all  # Examples/experiments (on PYTHONPATH)

OUT = os.path.join(os.environ.get('SURFACETRACKING_TEST_OUTPUT', '/tmp'), 'experiments_quick')
EXPECTED = {
    'exp1_translation': ['exp1_translation.png', 'exp1_translation_render.png',
                         'exp1_translation/translation.csv'],
    'exp2_rotation': ['exp2_rotation.csv', 'exp2_rotation.png', 'exp2_rotation_rotation.png',
                      'exp2_rotation_fused_rotation.png', 'exp2_rotation_screw.png'],
    'exp3_fairing': ['exp3_fairing.csv', 'exp3_fairing.png'],
    'exp4_orbit': ['exp4_orbit.csv', 'exp4_orbit.png', 'exp4_orbit_render.png'],
    'exp5_weighting': ['exp5_weighting.csv', 'exp5_weighting.png'],
    'exp6_adaptive': ['exp6_adaptive_rotation.csv', 'exp6_adaptive_orbit.csv',
                      'exp6_adaptive.png'],
    'exp7_convergence': ['exp7_convergence.csv', 'exp7_convergence.png'],
    'exp8_timing': ['exp8_timing.csv', 'exp8_timing.png'],
    'attributes': ['attributes.csv', 'attributes.png'],
    'exp9_fluid': ['exp9_fluid.csv', 'exp9_fluid.png', 'exp9_fluid_tiny.png',
                   'exp9_fluid/tiny_container_ceiling_series.csv'],
}


class RunAllQuick(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(OUT, ignore_errors=True)
        cmd = [sys.executable, run_all.__file__, '--quick', '--jobs', '2', '--out', OUT]
        cls.proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
        print(cls.proc.stdout[-3000:])
        print(cls.proc.stderr[-3000:], file=sys.stderr)

    def test_exit_status(self):
        self.assertEqual(self.proc.returncode, 0)

    def test_files(self):
        self.assertEqual({m.NAME for m in run_all.MODULES}, set(EXPECTED))
        for name, files in EXPECTED.items():
            for f in files:
                path = os.path.join(OUT, f)
                self.assertTrue(os.path.isfile(path) and os.path.getsize(path) > 100, path)
                if f.endswith('.png'):
                    with open(path, 'rb') as fh:
                        self.assertEqual(fh.read(8), b'\x89PNG\r\n\x1a\n', path)
        report = open(os.path.join(OUT, 'report.md')).read()
        for m in run_all.MODULES:
            self.assertIn(m.TITLE, report)
        self.assertIn('ball radius sigma', report)  # the scene parameters are printed

    def test_csv(self):
        with open(os.path.join(OUT, 'exp2_rotation.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 20)  # 4 scenes x 5 methods
        self.assertEqual({r['method'] for r in rows},
                         {'normal', 'total', 'curvature', 'rigid', 'band'})
        for r in rows:
            self.assertGreaterEqual(float(r['mean_err']), 0.0)

    def test_pvd_reads_back(self):
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        folder = os.path.join(OUT, 'exp2_rotation', 'rotation_rigid')
        pvd = open(os.path.join(folder, 'tracked.pvd')).read()
        files = [s.split('"')[0] for s in pvd.split('file="')[1:]]
        self.assertGreater(len(files), 1)
        for name in (files[0], files[-1]):
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(folder, name))
            reader.Update()
            poly = reader.GetOutput()
            self.assertGreater(poly.GetNumberOfPoints(), 100, name)
            self.assertIsNotNone(poly.GetPointData().GetArray('Error'))
            self.assertIsNotNone(poly.GetPointData().GetArray('Velocity'))


if __name__ == '__main__':
    unittest.main(verbosity=2)
