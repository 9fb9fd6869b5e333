#include "PvdSeries.h"

#include "Messages.h"

#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <stdexcept>

namespace surftrack_common
{
namespace fs = std::filesystem;
using SDDP = vtkStreamingDemandDrivenPipeline;

namespace
{
/// A hint for an XML file that fails to parse because it has an appended data section (raw or
/// encoded): VTK before 9.3.1 cannot read those with an expat library that defers reparsing
/// (expat 2.6, and the security updates of older ones such as Debian 12's), and reports
/// "invalid token".
std::string AppendedDataHint(const fs::path& file, const std::string& error)
{
  if (error.find("not well-formed (invalid token)") == std::string::npos)
  {
    return "";
  }
  std::ifstream in(file, std::ios::binary);
  std::string head(1 << 16, '\0');
  in.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head.find("<AppendedData") == std::string::npos
    ? ""
    : " (the file has appended data, which this VTK cannot read with this expat library; "
      "write it with inline binary data, vtkXMLWriter::SetDataModeToBinary)";
}

/// The series' grid, read from the first frame's information: WHOLE_EXTENT, and SPACING,
/// ORIGIN, DIRECTION as the file has them.
std::string FirstFrameGrid(const PvdFrame& first, vtkInformation* outInfo, int wholeExtent[6])
{
  vtkNew<vtkXMLImageDataReader> reader;
  const std::string error = ReadXMLFile(reader.Get(), first.File, true);
  if (!error.empty())
  {
    return error;
  }
  vtkInformation* frameInfo = reader->GetOutputInformation(0);
  frameInfo->Get(SDDP::WHOLE_EXTENT(), wholeExtent);
  outInfo->Set(SDDP::WHOLE_EXTENT(), wholeExtent, 6);
  for (vtkInformationDoubleVectorKey* key :
    { vtkDataObject::SPACING(), vtkDataObject::ORIGIN(), vtkDataObject::DIRECTION() })
  {
    if (frameInfo->Has(key))
    {
      outInfo->CopyEntry(frameInfo, key);
    }
  }
  return "";
}

/// Reads `frame` into `output`: the same extent as the first frame, with the field array.
std::string ReadFrame(const PvdFrame& frame, const PvdFrame& first, const int wholeExtent[6],
  const std::string& arrayName, vtkImageData* output)
{
  vtkNew<vtkXMLImageDataReader> reader;
  const std::string error = ReadXMLFile(reader.Get(), frame.File);
  if (!error.empty())
  {
    return error;
  }
  vtkImageData* image = reader->GetOutput();
  int extent[6];
  image->GetExtent(extent);
  if (!std::equal(extent, extent + 6, wholeExtent))
  {
    return "the frame " + Quoted(frame.File) + " has another grid extent than " +
      Quoted(first.File);
  }
  vtkPointData* pd = image->GetPointData();
  const bool found =
    arrayName.empty() ? pd->GetScalars() != nullptr : pd->GetArray(arrayName.c_str()) != nullptr;
  if (!found)
  {
    std::string names;
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
    {
      const char* name = pd->GetArrayName(a);
      names += std::string(a ? ", " : "") + (name ? name : "(unnamed)");
    }
    const std::string wanted = arrayName.empty()
      ? "active point scalars (choose an array with --array)"
      : "point array '" + arrayName + "'";
    return "the frame " + Quoted(frame.File) + " has no " + wanted +
      "; its point arrays: " + (names.empty() ? "none" : names);
  }
  output->ShallowCopy(image);
  return "";
}
}

std::string ReadXMLFile(vtkXMLReader* reader, const fs::path& file, bool informationOnly)
{
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetParserErrorObserver(errors);
  reader->SetFileName(file.string().c_str());
  if (informationOnly)
  {
    reader->UpdateInformation();
  }
  else
  {
    reader->Update();
  }
  if (!errors->Failed() && (informationOnly || reader->GetOutputDataObject(0)))
  {
    return "";
  }
  const std::string why = errors->Failed() ? errors->First : "no data";
  return "cannot read " + Quoted(file) + ": " + why + AppendedDataHint(file, why);
}

void CreateFolder(const fs::path& folder)
{
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder))
  {
    throw std::runtime_error("cannot create the output folder " + Quoted(folder) +
      (ec ? ": " + ec.message() : ": a file of that name exists"));
  }
}

std::vector<PvdFrame> ReadPvdCollection(const fs::path& pvd)
{
  std::error_code ec;
  if (!fs::is_regular_file(pvd, ec))
  {
    throw std::runtime_error(
      "cannot read " + Quoted(pvd) + ": " + (fs::exists(pvd, ec) ? "not a file" : "no such file"));
  }
  vtkNew<vtkXMLDataParser> parser;
  vtkNew<ErrorCatcher> errors;
  parser->AddObserver(vtkCommand::ErrorEvent, errors);
  parser->SetFileName(pvd.string().c_str());
  if (!parser->Parse() || errors->Failed())
  {
    throw std::runtime_error(Quoted(pvd) + " is not a ParaView collection (.pvd): " +
      (errors->Failed() ? errors->First : "cannot parse it as XML"));
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  const char* type = root ? root->GetAttribute("type") : nullptr;
  if (!root || std::strcmp(root->GetName(), "VTKFile") != 0 || !type ||
    std::strcmp(type, "Collection") != 0)
  {
    throw std::runtime_error(Quoted(pvd) +
      " is not a ParaView collection (.pvd): its root is not <VTKFile type=\"Collection\">");
  }
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection)
  {
    throw std::runtime_error(Quoted(pvd) + " has no <Collection> element");
  }
  std::vector<PvdFrame> frames;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* dataset = collection->GetNestedElement(i);
    if (std::strcmp(dataset->GetName(), "DataSet") != 0)
    {
      continue;
    }
    const char* file = dataset->GetAttribute("file");
    if (!file || !*file)
    {
      throw std::runtime_error(Quoted(pvd) + ": a <DataSet> has no file attribute");
    }
    double time = static_cast<double>(frames.size());
    if (dataset->GetAttribute("timestep") && !dataset->GetScalarAttribute("timestep", time))
    {
      throw std::runtime_error(
        Quoted(pvd) + ": bad timestep '" + dataset->GetAttribute("timestep") + "' of " + file);
    }
    const fs::path path(file);
    frames.push_back({ time, path.is_absolute() ? path : pvd.parent_path() / path });
  }
  if (frames.empty())
  {
    throw std::runtime_error(Quoted(pvd) + " lists no datasets");
  }
  std::stable_sort(frames.begin(), frames.end(),
    [](const PvdFrame& a, const PvdFrame& b) { return a.Time < b.Time; });
  for (std::size_t k = 0; k < frames.size(); ++k)
  {
    if (k > 0 && frames[k].Time - frames[k - 1].Time <= TimeSlack(frames[k].Time))
    {
      throw std::runtime_error(Quoted(pvd) + " has two datasets at time " + Number(frames[k].Time) +
        " (multi-part collections are not supported)");
    }
    if (!fs::is_regular_file(frames[k].File, ec))
    {
      throw std::runtime_error("the frame file " + Quoted(frames[k].File) + " (timestep " +
        Number(frames[k].Time) + ") listed in " + Quoted(pvd) + " does not exist");
    }
  }
  return frames;
}

vtkSmartPointer<TemporalImageSource> MakePvdSeriesSource(
  std::vector<PvdFrame> frames, const std::string& arrayName)
{
  if (frames.empty())
  {
    throw std::runtime_error("a series needs at least one frame");
  }
  // The frames and the first frame's extent, shared by the two callbacks.
  struct Series
  {
    std::vector<PvdFrame> Frames;
    std::string ArrayName;
    int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  };
  auto series = std::make_shared<Series>();
  series->Frames = std::move(frames);
  series->ArrayName = arrayName;
  std::vector<double> times;
  for (const PvdFrame& frame : series->Frames)
  {
    times.push_back(frame.Time);
  }
  auto source = vtkSmartPointer<TemporalImageSource>::New();
  source->SetTimeSteps(std::move(times));
  source->SetGridFunction([series](vtkInformation* info) {
    return FirstFrameGrid(series->Frames.front(), info, series->WholeExtent);
  });
  source->SetFrameFunction([series](std::size_t index, double, vtkImageData* output) {
    return ReadFrame(series->Frames[index], series->Frames.front(), series->WholeExtent,
      series->ArrayName, output);
  });
  return source;
}

PvdSeriesWriter::PvdSeriesWriter(fs::path pvd)
  : Pvd(std::move(pvd))
{
}

fs::path PvdSeriesWriter::FileOf(std::size_t k) const
{
  char suffix[32];
  std::snprintf(suffix, sizeof(suffix), "_%05zu.vtp", k);
  return this->Pvd.parent_path() / (this->Pvd.stem().string() + suffix);
}

void PvdSeriesWriter::Write(vtkPolyData* mesh, std::size_t k, double t)
{
  const fs::path file = this->FileOf(k);
  vtkNew<ErrorCatcher> errors;
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetInputData(mesh);
  writer->SetFileName(file.string().c_str());
  writer->SetDataModeToBinary(); // inline (base64), not appended: see the header
  // LZ4: a quarter of zlib's time for a fifth more bytes (the tracker's arrays are floats, which
  // zlib hardly compresses); ParaView and VTK read either.
  writer->SetCompressorTypeToLZ4();
  if (!writer->Write() || errors->Failed())
  {
    throw std::runtime_error(
      "cannot write " + Quoted(file) + (errors->Failed() ? ": " + errors->First : ""));
  }
  this->Meshes.emplace_back(t, file.filename());
}

void PvdSeriesWriter::WriteCollection() const
{
  // VTK has no .pvd writer outside ParaView; the file names are relative to the .pvd's folder.
  std::ofstream out(this->Pvd);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\">\n"
         "  <Collection>\n"
      << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const auto& mesh : this->Meshes)
  {
    out << "    <DataSet timestep=\"" << mesh.first << "\" group=\"\" part=\"0\" file=\""
        << mesh.second.string() << "\"/>\n";
  }
  out << "  </Collection>\n"
         "</VTKFile>\n";
  out.close();
  if (!out)
  {
    throw std::runtime_error("cannot write " + Quoted(this->Pvd));
  }
}
}
