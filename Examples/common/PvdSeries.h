/**
 * PvdSeries: time series on disk as ParaView collections (.pvd), read and written with plain VTK
 * (no ParaView classes): the .pvd is parsed with vtkXMLDataParser and written as text.
 *
 * Reading: ReadPvdCollection() lists the frames, MakePvdSeriesSource() serves them as a temporal
 * vtkImageData source (TemporalImageSource) that reads each .vti frame when it is requested.
 * Writing: PvdSeriesWriter writes meshes as .vtp files with inline binary data (LZ4), never
 * appended: VTK before 9.3.1 cannot read appended data with current expat libraries (expat 2.6, and
 * the security updates of older ones such as Debian 12's), and these files are meant to be read
 * back.
 */
#ifndef SurfaceTracking_PvdSeries_h
#define SurfaceTracking_PvdSeries_h

#include "TemporalImageSource.h"

#include "vtkSmartPointer.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkXMLReader;

namespace surftrack_common
{
/// Reads one XML file with `reader` (only its information when `informationOnly`). Returns ""
/// or the failure, "cannot read 'file': why", with the XML parser's own message when there is
/// one and a hint when the file has appended data this VTK cannot read.
std::string ReadXMLFile(
  vtkXMLReader* reader, const std::filesystem::path& file, bool informationOnly = false);

/// Creates `folder` and its parents if missing. Throws std::runtime_error.
void CreateFolder(const std::filesystem::path& folder);

/// One frame of a series: its time and its file.
struct PvdFrame
{
  double Time;
  std::filesystem::path File;
};

/// The frames of a ParaView collection, `<VTKFile type="Collection"><Collection><DataSet
/// timestep=".." file=".."/>...`, sorted by time; relative paths are taken from the .pvd's
/// folder. A DataSet without timestep gets its position in the list. Every frame file must
/// exist, and no two frames may share a time. Throws std::runtime_error.
std::vector<PvdFrame> ReadPvdCollection(const std::filesystem::path& pvd);

/// A temporal source over .vti frames. It publishes the frames' times and the grid (WHOLE_EXTENT,
/// SPACING, ORIGIN, DIRECTION) of the first frame, and for each requested time reads the frame
/// of that time. A frame that cannot be read, has another extent than the first, or lacks the
/// point array `arrayName` (empty: the active scalars) is an error of the request.
vtkSmartPointer<TemporalImageSource> MakePvdSeriesSource(
  std::vector<PvdFrame> frames, const std::string& arrayName);

/// Writes meshes as a ParaView collection: FOLDER/STEM.pvd listing FOLDER/STEM_NNNNN.vtp, where
/// NNNNN is the frame index each mesh is written with.
class PvdSeriesWriter
{
public:
  explicit PvdSeriesWriter(std::filesystem::path pvd);

  /// The file of frame k.
  std::filesystem::path FileOf(std::size_t k) const;
  /// Writes `mesh` (inline binary data) as frame k, at time t. Throws std::runtime_error.
  void Write(vtkPolyData* mesh, std::size_t k, double t);
  /// Writes the .pvd, listing the frames written so far. Throws std::runtime_error.
  void WriteCollection() const;

  const std::filesystem::path& Collection() const { return this->Pvd; }
  std::size_t Written() const { return this->Meshes.size(); }

private:
  std::filesystem::path Pvd;
  std::vector<std::pair<double, std::filesystem::path>> Meshes; // time, name beside the .pvd
};
}

#endif
