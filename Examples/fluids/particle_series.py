"""A particle time series (.pvd of .vtp frames) as a temporal VTK source, for plain VTK.

Plain VTK 9.2 has no reader of .pvd collections (ParaView's `vtkPVDReader` is one, in
`paraview.modules.vtkPVVTKExtensionsIOCore`); this source reads the collection's list of
(time, file) entries, announces them as TIME_STEPS and gives, for an UPDATE_TIME_STEP, the frame
at the last time step at or before it, read with vtkXMLPolyDataReader. Frames are kept in memory
after their first read (`keep=True`), so tracking several methods over one scene reads each file
once.

    series = ParticleSeries('out/fluids/dambreak/particles.pvd')
    field = vtkMetaballField(); field.SetInputConnection(series.GetOutputPort())
    field.UpdateTimeStep(0.6)
"""
import bisect
import os
import xml.etree.ElementTree as ET

from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def read_pvd(path):
    """[(time, absolute file name)] of a .pvd collection, sorted by time."""
    folder = os.path.dirname(os.path.abspath(path))
    entries = [(float(d.get('timestep')), os.path.join(folder, d.get('file')))
               for d in ET.parse(path).getroot().iter('DataSet')]
    return sorted(entries)


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() or reader.GetOutput().GetNumberOfPoints() == 0:
        raise RuntimeError('cannot read particles from ' + path)
    out = vtkPolyData()
    out.ShallowCopy(reader.GetOutput())
    return out


class ParticleSeries(VTKPythonAlgorithmBase):
    def __init__(self, pvd, keep=True):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1,
                                        outputType='vtkPolyData')
        self.entries = read_pvd(pvd)
        if not self.entries:
            raise RuntimeError('no data sets in ' + pvd)
        self.times = [t for t, _ in self.entries]
        self.keep = keep
        self.frames = {}
        self.reads = 0

    def frame(self, k):
        """The vtkPolyData of frame k (do not modify it)."""
        if k not in self.frames:
            self.reads += 1
            poly = read_vtp(self.entries[k][1])
            if not self.keep:
                return poly
            self.frames[k] = poly
        return self.frames[k]

    def index(self, t):
        """The frame at the last time step at or before t (the first one before the start)."""
        return max(0, bisect.bisect_right(self.times, t + 1e-9 * max(1.0, abs(t))) - 1)

    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        sddp = vtkStreamingDemandDrivenPipeline
        info.Set(sddp.TIME_STEPS(), self.times, len(self.times))
        info.Set(sddp.TIME_RANGE(), [self.times[0], self.times[-1]], 2)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        sddp = vtkStreamingDemandDrivenPipeline
        t = info.Get(sddp.UPDATE_TIME_STEP()) if info.Has(sddp.UPDATE_TIME_STEP()) \
            else self.times[0]
        k = self.index(t)
        out = vtkPolyData.GetData(outInfo)
        out.ShallowCopy(self.frame(k))
        out.GetInformation().Set(out.DATA_TIME_STEP(), self.times[k])
        return 1
