"""One process, output pieces (as a streaming consumer or a parallel pipeline asks for them): with
several pieces, piece 0 tracks the whole mesh exactly as the serial run (bitwise) and says so in a
warning; the other pieces are empty, with every array (the surface input's and the tracker's);
asking for another piece leaves piece 0's cache alone; an input that gives only a piece of the
grid is an error, not a silently wrong mesh."""
import os
import sys
import unittest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkImagingCore import vtkExtractVOI
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'Python'))
from tracking_test_utils import Messages, ScenePipeline  # noqa: E402

from surfacetracking import vtkSurfaceTracker  # noqa: E402


def points(mesh):
    return vtk_to_numpy(mesh.GetPoints().GetData()).copy()


class TrackerPieces(unittest.TestCase):
    def setUp(self):
        self.p = ScenePipeline(grid=32, frames=24, revolutions=0.25)
        self.messages = Messages(self.p.tracker)

    def test_piece_zero_is_serial_and_others_empty(self):
        tracker = self.p.tracker
        tracker.UpdateTimeStep(0.25)
        serial = vtkPolyData()
        serial.DeepCopy(tracker.GetOutput())
        self.assertGreater(serial.GetNumberOfPoints(), 500)
        self.assertEqual(self.messages.warnings, [])

        self.p.tracker.ResetCache()
        tracker.UpdateTimeStep(0.25, 0, 3, 0)
        piece0 = tracker.GetOutput()
        np.testing.assert_array_equal(points(piece0), points(serial))
        for k in range(serial.GetPointData().GetNumberOfArrays()):
            name = serial.GetPointData().GetArrayName(k)
            np.testing.assert_array_equal(vtk_to_numpy(piece0.GetPointData().GetArray(name)),
                                          vtk_to_numpy(serial.GetPointData().GetArray(name)))
        self.assertEqual(piece0.GetNumberOfCells(), serial.GetNumberOfCells())
        self.assertEqual(len(self.messages.warnings), 1)
        self.assertIn('piece 0 reads the whole field', self.messages.warnings[0])
        # The default, band flow, is distributed: only the pieces without processes gather here.
        self.assertNotIn('are not distributed', self.messages.warnings[0])

        cached = tracker.GetCachedTimeIndex()
        for piece in (1, 2):
            tracker.UpdateTimeStep(0.25, piece, 3, 0)
            out = tracker.GetOutput()
            self.assertEqual(out.GetNumberOfPoints(), 0)
            self.assertEqual(out.GetNumberOfCells(), 0)
            names = {out.GetPointData().GetArrayName(k)
                     for k in range(out.GetPointData().GetNumberOfArrays())}
            self.assertEqual(names, {serial.GetPointData().GetArrayName(k)
                                     for k in range(serial.GetPointData().GetNumberOfArrays())})
            self.assertEqual(tracker.GetCachedTimeIndex(), cached, 'piece %d touched the cache' % piece)
        # Piece 0 again: from the cache, no second warning for the same number of pieces.
        tracker.UpdateTimeStep(0.25, 0, 3, 0)
        np.testing.assert_array_equal(points(tracker.GetOutput()), points(serial))
        self.assertEqual(len(self.messages.warnings), 1)
        self.assertEqual(self.messages.errors, [])

    def test_topology_change_gathers_and_says_why(self):
        tracker = self.p.tracker
        tracker.SetRemeshing(True)
        tracker.SetTopologyChange(True)
        tracker.UpdateTimeStep(0.125, 0, 3, 0)
        self.assertGreater(tracker.GetOutput().GetNumberOfPoints(), 500)
        self.assertFalse(tracker.GetDistributed())
        self.assertEqual(len(self.messages.warnings), 1, self.messages.warnings)
        self.assertIn('(topology change is not distributed): piece 0 reads the whole field',
                      self.messages.warnings[0])

    def test_empty_pieces_have_the_surface_arrays(self):
        self.p.field.UpdateTimeStep(0.0)
        contour = vtkFlyingEdges3D()
        contour.SetInputData(self.p.field.GetOutput())
        contour.SetValue(0, 0.0)
        contour.Update()
        surface = vtkPolyData()
        surface.DeepCopy(contour.GetOutput())
        labels = vtkIntArray()
        labels.SetName('Label')
        labels.SetNumberOfTuples(surface.GetNumberOfPoints())
        labels.Fill(7)
        surface.GetPointData().AddArray(labels)
        cell = vtkIntArray()
        cell.SetName('Patch')
        cell.SetNumberOfTuples(surface.GetNumberOfCells())
        cell.Fill(3)
        surface.GetCellData().AddArray(cell)
        tracker = self.p.tracker
        tracker.SetSurfaceData(surface)
        tracker.UpdateTimeStep(0.125, 1, 2, 0)
        out = tracker.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), 0)
        self.assertIsNotNone(out.GetPointData().GetArray('Label'))
        self.assertIsNotNone(out.GetCellData().GetArray('Patch'))
        self.assertIsNotNone(out.GetPointData().GetArray('Status'))
        tracker.UpdateTimeStep(0.125, 0, 2, 0)
        out = tracker.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), surface.GetNumberOfPoints())
        self.assertTrue((vtk_to_numpy(out.GetPointData().GetArray('Label')) == 7).all())

    def test_an_input_that_gives_a_piece_is_an_error(self):
        # An upstream that ignores the request for the whole grid and gives a sub-extent.
        self.p.field.UpdateTimeStep(0.0)
        voi = vtkExtractVOI()
        voi.SetInputData(self.p.field.GetOutput())
        voi.SetVOI(0, 31, 0, 31, 0, 15)
        voi.Update()
        part = voi.GetOutput()
        tracker = vtkSurfaceTracker()
        messages = Messages(tracker)

        from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
        from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP

        class PieceSource(VTKPythonAlgorithmBase):
            """Whole extent: the full grid; data: a piece of it."""

            def __init__(self):
                VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                                outputType='vtkImageData')

            def RequestInformation(self, request, inInfo, outInfo):
                outInfo.GetInformationObject(0).Set(SDDP.WHOLE_EXTENT(), 0, 31, 0, 31, 0, 31)
                return 1

            def RequestData(self, request, inInfo, outInfo):
                out = outInfo.GetInformationObject(0).Get(vtkPolyData.DATA_OBJECT())
                out.ShallowCopy(part)
                return 1

        source = PieceSource()
        tracker.SetInputConnection(source.GetOutputPort())
        tracker.Update()
        self.assertEqual(tracker.GetOutput().GetNumberOfPoints(), 0)
        self.assertTrue(any('piece of the grid' in e for e in messages.errors), messages.errors)


if __name__ == '__main__':
    unittest.main()
