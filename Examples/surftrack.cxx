/**
 * surftrack: track a surface through a time series of implicit fields, from the command line.
 *
 * The series is either a ParaView collection (.pvd) of image data files (.vti), read frame by
 * frame by a small temporal source (FrameSeriesReader, below), or one of the paper's scenes
 * (vtkPaperSceneSource -> vtkMetaballField), whose exact rigid motion gives the tracking error.
 * vtkSurfaceTracker is driven one time step at a time (UpdateTimeStep(t_k) for k = 0, 1, ...), so
 * each step is timed alone and the mesh of every due frame is written as it comes.
 *
 * Only plain VTK is used (no ParaView classes); the .pvd is parsed with vtkXMLDataParser and
 * written as text. Every VTK error is caught (the program installs its own vtkOutputWindow) and
 * ends the program with one line "surftrack: error: ..." and exit status 1; bad usage exits 2.
 * Run `surftrack --help` for the options.
 */
#include "vtkMetaballField.h"
#include "vtkPaperSceneSource.h"
#include "vtkSurfaceTracker.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkImageAlgorithm.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLReader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef _WIN32
#include <io.h>
#define surftrack_isatty(fd) _isatty(fd)
#define surftrack_fileno(f) _fileno(f)
#else
#include <unistd.h>
#define surftrack_isatty(fd) isatty(fd)
#define surftrack_fileno(f) fileno(f)
#endif

namespace
{
namespace fs = std::filesystem;
using SDDP = vtkStreamingDemandDrivenPipeline;

/// Bad command line: exit status 2. Any other std::exception is a runtime failure: exit status 1.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Slack for comparing time values, as vtkSurfaceTracker does.
double TimeSlack(double t)
{
  return 1e-9 * (std::abs(t) + 1.0);
}

std::string Quoted(const fs::path& path)
{
  return "'" + path.string() + "'";
}

std::string Number(double value)
{
  std::ostringstream text;
  text << value;
  return text.str();
}

//------------------------------------------------------------------------------
// VTK messages.

/// VTK's message text, "ERROR: In file.cxx, line 42\nvtkClass (0x1234): what\n\n...", as "what":
/// the header line, the object description and anything after the first line (such as the
/// vtkInformation dump of an executive's "returned failure") are dropped.
std::string OneLine(const char* text)
{
  std::string s = text ? text : "";
  for (const char* header : { "ERROR: In ", "Warning: In ", "Generic Warning: In " })
  {
    if (s.rfind(header, 0) == 0)
    {
      const auto nl = s.find('\n');
      s = nl == std::string::npos ? "" : s.substr(nl + 1);
      break;
    }
  }
  const auto begin = s.find_first_not_of(" \t\n");
  s = begin == std::string::npos ? "" : s.substr(begin);
  s = s.substr(0, s.find('\n'));
  static const std::regex description(R"(^[A-Za-z_][A-Za-z0-9_:]* \([^)]*\): )");
  s = std::regex_replace(s, description, "", std::regex_constants::format_first_only);
  const auto end = s.find_last_not_of(" \t\r");
  return end == std::string::npos ? "" : s.substr(0, end + 1);
}

/// The program's vtkOutputWindow: errors are kept (the first one becomes the program's error
/// message), warnings go to stderr as one line each unless quiet, debug text is dropped.
class MessageLog : public vtkOutputWindow
{
public:
  static MessageLog* New();
  vtkTypeMacro(MessageLog, vtkOutputWindow);

  void DisplayErrorText(const char* text) override { this->Errors.push_back(OneLine(text)); }
  void DisplayWarningText(const char* text) override { this->Warn(text); }
  void DisplayGenericWarningText(const char* text) override { this->Warn(text); }
  void DisplayDebugText(const char*) override {}
  void DisplayText(const char* text) override
  {
    if (!this->Quiet)
    {
      std::cerr << text;
    }
  }

  bool HasErrors() const { return !this->Errors.empty(); }

  /// "context: first error" (or the context alone), and forget the errors.
  std::string Take(const std::string& context)
  {
    std::string message = context;
    if (!this->Errors.empty() && !this->Errors.front().empty())
    {
      message += (message.empty() ? "" : ": ") + this->Errors.front();
    }
    this->Errors.clear();
    return message;
  }

  bool Quiet = false;

private:
  void Warn(const char* text)
  {
    if (!this->Quiet)
    {
      std::cerr << "surftrack: warning: " << OneLine(text) << "\n";
    }
  }

  std::vector<std::string> Errors;
};
vtkStandardNewMacro(MessageLog);

/// Catches the errors of one VTK object instead of letting them reach the output window, so that
/// the owner can report them with context (which file, which frame).
class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    if (this->First.empty())
    {
      this->First = OneLine(static_cast<const char*>(callData));
      this->First = this->First.empty() ? "unknown error" : this->First;
    }
  }
  bool Failed() const { return !this->First.empty(); }
  std::string First;
};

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

/// Reads one XML file with `reader` (only its information when `informationOnly`). Returns ""
/// or the failure, "cannot read 'file': why", with the XML parser's own message when there is one.
std::string ReadXMLFile(vtkXMLReader* reader, const fs::path& file, bool informationOnly = false)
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

//------------------------------------------------------------------------------
// The input series.

/// One frame of a series: its time and its file.
struct Frame
{
  double Time;
  fs::path File;
};

/// The frames of a ParaView collection, `<VTKFile type="Collection"><Collection><DataSet
/// timestep=".." file=".."/>...`, sorted by time; relative paths are taken from the .pvd's folder.
/// A DataSet without timestep gets its position in the list. Every frame file must exist.
std::vector<Frame> ReadCollection(const fs::path& pvd)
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
  std::vector<Frame> frames;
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
  std::stable_sort(
    frames.begin(), frames.end(), [](const Frame& a, const Frame& b) { return a.Time < b.Time; });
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

/// A temporal source over a list of .vti frames. It publishes the frames' times as TIME_STEPS
/// and the grid (WHOLE_EXTENT, SPACING, ORIGIN, DIRECTION) of the first frame, and for each
/// UPDATE_TIME_STEP reads the frame with that time (the last one at or before it). A frame that
/// cannot be read, has another extent than the first, or lacks the field array is an error.
class FrameSeriesReader : public vtkImageAlgorithm
{
public:
  static FrameSeriesReader* New();
  vtkTypeMacro(FrameSeriesReader, vtkImageAlgorithm);

  void SetFrames(std::vector<Frame> frames)
  {
    this->Frames = std::move(frames);
    this->Modified();
  }

  /// The point array the tracker will use; empty: the active scalars.
  void SetArrayName(const std::string& name)
  {
    this->ArrayName = name;
    this->Modified();
  }

protected:
  FrameSeriesReader() { this->SetNumberOfInputPorts(0); }

  int RequestInformation(
    vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector) override
  {
    if (this->Frames.empty())
    {
      vtkErrorMacro("no frames");
      return 0;
    }
    vtkNew<vtkXMLImageDataReader> reader;
    const std::string error = ReadXMLFile(reader.Get(), this->Frames.front().File, true);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    vtkInformation* frameInfo = reader->GetOutputInformation(0);
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    frameInfo->Get(SDDP::WHOLE_EXTENT(), this->WholeExtent);
    outInfo->Set(SDDP::WHOLE_EXTENT(), this->WholeExtent, 6);
    for (vtkInformationDoubleVectorKey* key :
      { vtkDataObject::SPACING(), vtkDataObject::ORIGIN(), vtkDataObject::DIRECTION() })
    {
      if (frameInfo->Has(key))
      {
        outInfo->CopyEntry(frameInfo, key);
      }
    }
    std::vector<double> times;
    for (const Frame& frame : this->Frames)
    {
      times.push_back(frame.Time);
    }
    outInfo->Set(SDDP::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
    const double range[2] = { times.front(), times.back() };
    outInfo->Set(SDDP::TIME_RANGE(), range, 2);
    return 1;
  }

  int RequestData(
    vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector) override
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    std::size_t index = 0;
    if (outInfo->Has(SDDP::UPDATE_TIME_STEP()))
    {
      const double t = outInfo->Get(SDDP::UPDATE_TIME_STEP());
      while (index + 1 < this->Frames.size() && this->Frames[index + 1].Time <= t + TimeSlack(t))
      {
        ++index;
      }
    }
    const Frame& frame = this->Frames[index];
    vtkNew<vtkXMLImageDataReader> reader;
    const std::string error = ReadXMLFile(reader.Get(), frame.File);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    vtkImageData* image = reader->GetOutput();
    int extent[6];
    image->GetExtent(extent);
    if (!std::equal(extent, extent + 6, this->WholeExtent))
    {
      vtkErrorMacro("the frame " << Quoted(frame.File) << " has another grid extent than "
                                 << Quoted(this->Frames.front().File));
      return 0;
    }
    vtkPointData* pd = image->GetPointData();
    const bool found = this->ArrayName.empty() ? pd->GetScalars() != nullptr
                                               : pd->GetArray(this->ArrayName.c_str()) != nullptr;
    if (!found)
    {
      std::string names;
      for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
      {
        const char* name = pd->GetArrayName(a);
        names += std::string(a ? ", " : "") + (name ? name : "(unnamed)");
      }
      const std::string wanted = this->ArrayName.empty()
        ? "active point scalars (choose an array with --array)"
        : "point array '" + this->ArrayName + "'";
      vtkErrorMacro("the frame " << Quoted(frame.File) << " has no " << wanted
                                 << "; its point arrays: " << (names.empty() ? "none" : names));
      return 0;
    }
    vtkImageData* output = vtkImageData::GetData(outputVector, 0);
    output->ShallowCopy(image);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), frame.Time);
    return 1;
  }

private:
  std::vector<Frame> Frames;
  std::string ArrayName;
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
};
vtkStandardNewMacro(FrameSeriesReader);

//------------------------------------------------------------------------------
// The command line.

struct NamedValue
{
  const char* Name;
  int Value;
};
const NamedValue FormulaNames[] = { { "kanatani", vtkSurfaceTracker::KANATANI },
  { "belyaev", vtkSurfaceTracker::BELYAEV } };
template <std::size_t N>
const char* NameOf(const NamedValue (&table)[N], int value)
{
  for (const NamedValue& entry : table)
  {
    if (entry.Value == value)
    {
      return entry.Name;
    }
  }
  return "?";
}

template <std::size_t N>
int ValueOf(const NamedValue (&table)[N], const std::string& option, const std::string& name)
{
  std::string known;
  for (const NamedValue& entry : table)
  {
    if (name == entry.Name)
    {
      return entry.Value;
    }
    known += std::string(known.empty() ? "" : ", ") + entry.Name;
  }
  throw UsageError("unknown " + option + " '" + name + "' (one of: " + known + ")");
}

// Scene and method names come from the module (vtkPaperSceneSource::GetSceneName,
// vtkSurfaceTracker::GetVelocityMethodName), so the CLI, the viewer and Python agree.
const char* MethodName(int method)
{
  const char* name = vtkSurfaceTracker::GetVelocityMethodName(method);
  return name ? name : "?";
}

std::string KnownNames(const char* (*nameOf)(int), int count)
{
  std::string known;
  for (int v = 0; v < count; ++v)
  {
    known += std::string(known.empty() ? "" : ", ") + nameOf(v);
  }
  return known;
}

int MethodFromName(const std::string& option, const std::string& name)
{
  const int method = vtkSurfaceTracker::GetVelocityMethodFromName(name.c_str());
  if (method < 0)
  {
    throw UsageError("unknown " + option + " '" + name + "' (one of: " +
      KnownNames(
        vtkSurfaceTracker::GetVelocityMethodName, vtkSurfaceTracker::RIGID_COMPLETION + 1) +
      ")");
  }
  return method;
}

int SceneFromName(const std::string& option, const std::string& name)
{
  const int scene = vtkPaperSceneSource::GetSceneFromName(name.c_str());
  if (scene < 0)
  {
    throw UsageError("unknown " + option + " '" + name + "' (one of: " +
      KnownNames(vtkPaperSceneSource::GetSceneName, vtkPaperSceneSource::SCREW + 1) + ")");
  }
  return scene;
}

/// Everything the command line sets. The tracker and scene defaults are read from default
/// instances of the classes (see DefaultOptions), so they are stated in one place only.
struct Options
{
  fs::path Series;  // FIELD.pvd; empty in scene mode
  fs::path Surface; // --surface: initial mesh; empty: contour the first frame
  int Scene = -1;   // --scene: a vtkPaperSceneSource::SceneType; -1: read Series
  double Revolutions = 0;
  int FramesPerRevolution = 0;
  int Grid = 64;         // scene field: Grid^3 samples
  std::string ArrayName; // empty: the active scalars

  std::vector<int> Methods; // vtkSurfaceTracker::VelocityMethods, run in turn
  int Formula = 0;
  double Iso = 0;
  double LevelSetWeight = 0;
  double TotalVelocityWeight = 0;
  double CurvatureWeight = 0;
  double SingularThreshold = 0;
  double NeighbourhoodRadius = 0;
  double CompletionThreshold = 0;
  double RigidDamping = 0;
  int FairingIterations = 0;
  double FairingStiffness = 0;
  bool AdaptiveStiffness = false;
  double StartTime = -std::numeric_limits<double>::infinity();
  double EndTime = std::numeric_limits<double>::infinity();

  int Every = 1;   // write every Every-th frame (and the last)
  int Threads = 0; // 0: VTK's default SMP backend and thread count
  bool Quiet = false;
  fs::path Output = "surftrack-out";
  bool Help = false;
};

Options DefaultOptions()
{
  vtkNew<vtkSurfaceTracker> tracker;
  vtkNew<vtkPaperSceneSource> scene;
  Options o;
  o.Revolutions = scene->GetRevolutions();
  o.FramesPerRevolution = scene->GetFramesPerRevolution();
  o.Methods = { tracker->GetVelocityMethod() };
  o.Formula = tracker->GetCurvatureFormula();
  o.Iso = tracker->GetIsoValue();
  o.LevelSetWeight = tracker->GetLevelSetWeight();
  o.TotalVelocityWeight = tracker->GetTotalVelocityWeight();
  o.CurvatureWeight = tracker->GetCurvatureWeight();
  o.SingularThreshold = tracker->GetSingularValueThreshold();
  o.NeighbourhoodRadius = tracker->GetNeighbourhoodRadius();
  o.CompletionThreshold = tracker->GetCompletionThreshold();
  o.RigidDamping = tracker->GetRigidDamping();
  o.FairingIterations = tracker->GetFairingIterations();
  o.FairingStiffness = tracker->GetFairingStiffness();
  o.AdaptiveStiffness = tracker->GetAdaptiveStiffness();
  return o;
}

void PrintUsage(std::ostream& os)
{
  const Options d = DefaultOptions();
  os << "usage: surftrack FIELD.pvd [--surface INITIAL.vtp] [options]\n"
        "       surftrack --scene rotation|translation|orbit|fused|screw [options]\n"
        "\n"
        "Tracks a triangle mesh of the surface f = ISO through a time series of implicit\n"
        "fields f(x, t) with vtkSurfaceTracker (surface velocity by curvature invariance) and\n"
        "writes the mesh of each frame. The series is a ParaView collection (.pvd) of image\n"
        "data (.vti), or a built-in scene of the paper, whose exact motion gives the error.\n"
        "\n"
        "Input:\n"
        "  FIELD.pvd                  collection of .vti frames (each DataSet's timestep, file)\n"
        "  --surface INITIAL.vtp      initial mesh (default: contour of the first frame)\n"
        "  --array NAME               point array of the field (default: the active scalars)\n"
        "  --scene NAME               built-in scene instead of FIELD.pvd: rotation, translation,\n"
        "                             orbit, fused or screw (vtkPaperSceneSource)\n"
        "  --revolutions R            scene length in revolutions (default "
     << d.Revolutions << ")\n"
     << "  --frames-per-revolution N  scene time steps per revolution (default "
     << d.FramesPerRevolution << ")\n"
     << "  --grid N                   scene field sampled on N^3 points (default " << d.Grid
     << ")\n"
        "\n"
        "Tracking:\n"
        "  --method LIST              normal, total, curvature or rigid, or a comma list run\n"
        "                             in turn, each into DIR/METHOD/ (default "
     << MethodName(d.Methods.front()) << ")\n"
     << "  --formula NAME             Gaussian curvature: kanatani or belyaev (default "
     << NameOf(FormulaNames, d.Formula) << ")\n"
     << "  --iso V                    iso value of the tracked surface (default " << d.Iso << ")\n"
     << "  --level-set-weight W       weight of the level-set row (default " << d.LevelSetWeight
     << ")\n"
     << "  --total-velocity-weight W  weight of the total-velocity rows (default "
     << d.TotalVelocityWeight << ")\n"
     << "  --curvature-weight W       weight of the curvature rows (default " << d.CurvatureWeight
     << ")\n"
     << "  --singular-threshold S     relative singular-value cut-off, in [0, 1] (default "
     << d.SingularThreshold << ")\n"
     << "  --neighbourhood-radius R   rigid: neighbourhood radius, in median curvature radii\n"
     << "                             of the initial surface (default " << d.NeighbourhoodRadius
     << ")\n"
     << "  --completion-threshold S   rigid: damping toward the neighbourhood's rigid motion\n"
     << "                             (default " << d.CompletionThreshold << ")\n"
     << "  --rigid-damping D          rigid: damping of the fitted rotation (default "
     << d.RigidDamping << ")\n"
     << "  --fairing-iterations N     fairing passes per step, 0 for none (default "
     << d.FairingIterations << ")\n"
     << "  --fairing-stiffness S      spring stiffness, in [0, 1] (default " << d.FairingStiffness
     << ")\n"
        "  --adaptive-stiffness       per-vertex stiffness S (1 - Determinacy)\n"
        "  --start-time T             first time step at or after T (default: the first)\n"
        "  --end-time T               last time step at or before T (default: the last)\n"
        "  --threads N                N threads (vtkSMPTools; STDThread backend when N > 1;\n"
        "                             default: VTK's default backend)\n"
        "\n"
        "Output:\n"
        "  -o, --output DIR           output folder, created if missing (default "
     << d.Output.string() << ")\n"
     << "  --every K                  write every K-th frame, and the last (default " << d.Every
     << ")\n"
        "  --quiet                    no progress and no warnings on stderr\n"
        "  -h, --help                 print this help and exit\n"
        "\n"
        "Writes DIR/tracked.pvd and DIR/tracked_NNNNN.vtp (NNNNN: frame index from the start)\n"
        "with the tracker's point arrays; with several methods, DIR/METHOD/... for each and\n"
        "DIR/summary.csv. In scene mode each mesh also has the point array ExactPositionError\n"
        "(distance from the exact position), and the summary gives its mean and max in % of\n"
        "the ball radius, at the end and averaged over the frames after the first.\n"
        "Input files are never overwritten.\n"
        "Exit status: 0 success, 1 runtime failure, 2 bad usage.\n";
}

double ParseDouble(
  const std::string& option, const std::string& text, double lo = -HUGE_VAL, double hi = HUGE_VAL)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
  {
    throw UsageError(option + " needs a number, not '" + text + "'");
  }
  if (v < lo || v > hi)
  {
    std::ostringstream range;
    range << option << " must be in [" << lo << ", " << hi << "], not " << text;
    throw UsageError(range.str());
  }
  return v;
}

int ParseInt(const std::string& option, const std::string& text, int lo, int hi = 1 << 30)
{
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0')
  {
    throw UsageError(option + " needs an integer, not '" + text + "'");
  }
  if (v < lo || v > hi)
  {
    throw UsageError(option + " must be at least " + std::to_string(lo) +
      (hi < (1 << 30) ? " and at most " + std::to_string(hi) : "") + ", not " + text);
  }
  return static_cast<int>(v);
}

std::vector<int> ParseMethods(const std::string& option, const std::string& list)
{
  std::vector<int> methods;
  std::stringstream items(list);
  for (std::string item; std::getline(items, item, ',');)
  {
    const int method = MethodFromName(option, item);
    if (std::find(methods.begin(), methods.end(), method) != methods.end())
    {
      throw UsageError(option + " lists '" + item + "' twice");
    }
    methods.push_back(method);
  }
  if (methods.empty() || list.back() == ',')
  {
    throw UsageError(option + " needs a method name or a comma list of them");
  }
  return methods;
}

Options ParseArguments(int argc, char* argv[])
{
  Options o = DefaultOptions();
  bool sceneOptions = false;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg.size() < 2 || arg[0] != '-')
    {
      if (!o.Series.empty())
      {
        throw UsageError("more than one input series ('" + o.Series.string() + "', '" + arg + "')");
      }
      o.Series = arg;
      continue;
    }
    // "--name=value" or "--name value".
    std::string inlineValue;
    bool hasInline = false;
    const auto eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos)
    {
      inlineValue = arg.substr(eq + 1);
      hasInline = true;
      arg = arg.substr(0, eq);
    }
    auto value = [&]() -> std::string {
      if (hasInline)
      {
        hasInline = false;
        return inlineValue;
      }
      // A missing value, not an option taken as one: "--every --quiet" is an error.
      const std::string next = i + 1 < argc ? argv[i + 1] : "";
      if (i + 1 >= argc || next.rfind("--", 0) == 0 || next == "-o" || next == "-h")
      {
        throw UsageError(arg + " needs a value");
      }
      return argv[++i];
    };
    auto flag = [&]() {
      if (hasInline)
      {
        throw UsageError(arg + " takes no value");
      }
      return true;
    };

    if (arg == "-h" || arg == "--help")
    {
      o.Help = flag();
    }
    else if (arg == "--surface")
    {
      o.Surface = value();
    }
    else if (arg == "--array")
    {
      o.ArrayName = value();
    }
    else if (arg == "--scene")
    {
      o.Scene = SceneFromName("scene", value());
    }
    else if (arg == "--revolutions")
    {
      o.Revolutions = ParseDouble(arg, value(), 0.0);
      sceneOptions = true;
    }
    else if (arg == "--frames-per-revolution")
    {
      o.FramesPerRevolution = ParseInt(arg, value(), 1);
      sceneOptions = true;
    }
    else if (arg == "--grid")
    {
      o.Grid = ParseInt(arg, value(), 6, 2048);
      sceneOptions = true;
    }
    else if (arg == "--method")
    {
      o.Methods = ParseMethods(arg, value());
    }
    else if (arg == "--formula")
    {
      o.Formula = ValueOf(FormulaNames, "formula", value());
    }
    else if (arg == "--iso")
    {
      o.Iso = ParseDouble(arg, value());
    }
    else if (arg == "--level-set-weight")
    {
      o.LevelSetWeight = ParseDouble(arg, value(), 0.0);
    }
    else if (arg == "--total-velocity-weight")
    {
      o.TotalVelocityWeight = ParseDouble(arg, value(), 0.0);
    }
    else if (arg == "--curvature-weight")
    {
      o.CurvatureWeight = ParseDouble(arg, value(), 0.0);
    }
    else if (arg == "--singular-threshold")
    {
      o.SingularThreshold = ParseDouble(arg, value(), 0.0, 1.0);
    }
    else if (arg == "--neighbourhood-radius")
    {
      o.NeighbourhoodRadius = ParseDouble(arg, value(), 1e-3);
    }
    else if (arg == "--completion-threshold")
    {
      o.CompletionThreshold = ParseDouble(arg, value(), 0.0);
    }
    else if (arg == "--rigid-damping")
    {
      o.RigidDamping = ParseDouble(arg, value(), 0.0, 1.0);
    }
    else if (arg == "--fairing-iterations")
    {
      o.FairingIterations = ParseInt(arg, value(), 0);
    }
    else if (arg == "--fairing-stiffness")
    {
      o.FairingStiffness = ParseDouble(arg, value(), 0.0, 1.0);
    }
    else if (arg == "--adaptive-stiffness")
    {
      o.AdaptiveStiffness = flag();
    }
    else if (arg == "--start-time")
    {
      o.StartTime = ParseDouble(arg, value());
    }
    else if (arg == "--end-time")
    {
      o.EndTime = ParseDouble(arg, value());
    }
    else if (arg == "--every")
    {
      o.Every = ParseInt(arg, value(), 1);
    }
    else if (arg == "--threads")
    {
      o.Threads = ParseInt(arg, value(), 1, 4096);
    }
    else if (arg == "--quiet")
    {
      o.Quiet = flag();
    }
    else if (arg == "-o" || arg == "--output")
    {
      o.Output = value();
      if (o.Output.empty())
      {
        throw UsageError(arg + " needs a folder name");
      }
    }
    else
    {
      throw UsageError("unknown option '" + arg + "'");
    }
    if (hasInline)
    {
      throw UsageError(arg + " takes no value");
    }
  }
  if (o.Help)
  {
    return o;
  }
  if (o.Scene >= 0 && !o.Series.empty())
  {
    throw UsageError("give either FIELD.pvd or --scene, not both");
  }
  if (o.Scene < 0 && o.Series.empty())
  {
    throw UsageError("no input: give FIELD.pvd or --scene NAME");
  }
  if (o.Scene < 0 && sceneOptions)
  {
    throw UsageError("--revolutions, --frames-per-revolution and --grid need --scene");
  }
  if (o.EndTime < o.StartTime)
  {
    throw UsageError("--end-time is before --start-time");
  }
  return o;
}

//------------------------------------------------------------------------------
// Output.

/// The frames to track (times from the start time to the end time) and which of them to write.
struct Plan
{
  std::vector<double> Times;
  std::vector<bool> Write;
};

Plan MakePlan(const std::vector<double>& steps, const Options& o)
{
  if (o.StartTime > steps.back() + TimeSlack(steps.back()))
  {
    throw std::runtime_error("--start-time " + Number(o.StartTime) +
      " is after the last time step, " + Number(steps.back()));
  }
  Plan plan;
  for (double t : steps)
  {
    if (t <= o.EndTime + TimeSlack(o.EndTime))
    {
      plan.Times.push_back(t);
    }
  }
  if (plan.Times.empty())
  {
    throw std::runtime_error("no time step at or before --end-time " + Number(o.EndTime) +
      " (the first is " + Number(steps.front()) + ")");
  }
  const std::size_t n = plan.Times.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    plan.Write.push_back(k % static_cast<std::size_t>(o.Every) == 0 || k + 1 == n);
  }
  return plan;
}

fs::path MeshFileName(std::size_t k)
{
  char name[32];
  std::snprintf(name, sizeof(name), "tracked_%05zu.vtp", k);
  return name;
}

fs::path MethodFolder(const Options& o, int method)
{
  return o.Methods.size() > 1 ? o.Output / MethodName(method) : o.Output;
}

/// Refuses (UsageError) when a file the run would write is one of the input files.
void CheckNoInputOverwritten(
  const Options& o, const Plan& plan, const std::vector<fs::path>& inputs)
{
  std::vector<fs::path> outputs;
  for (int method : o.Methods)
  {
    const fs::path folder = MethodFolder(o, method);
    outputs.push_back(folder / "tracked.pvd");
    for (std::size_t k = 0; k < plan.Times.size(); ++k)
    {
      if (plan.Write[k])
      {
        outputs.push_back(folder / MeshFileName(k));
      }
    }
  }
  if (o.Methods.size() > 1)
  {
    outputs.push_back(o.Output / "summary.csv");
  }
  for (const fs::path& out : outputs)
  {
    for (const fs::path& in : inputs)
    {
      std::error_code ec;
      if (fs::equivalent(out, in, ec) && !ec)
      {
        throw UsageError("the output " + Quoted(out) + " would overwrite the input " + Quoted(in) +
          "; choose another output folder (-o)");
      }
    }
  }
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

/// A ParaView collection of the written meshes, as XML text (VTK has no .pvd writer outside
/// ParaView); file names are relative to the collection's folder.
void WriteCollection(const fs::path& pvd, const std::vector<std::pair<double, fs::path>>& meshes)
{
  std::ofstream out(pvd);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"Collection\" version=\"0.1\">\n"
         "  <Collection>\n"
      << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const auto& mesh : meshes)
  {
    out << "    <DataSet timestep=\"" << mesh.first << "\" group=\"\" part=\"0\" file=\""
        << mesh.second.string() << "\"/>\n";
  }
  out << "  </Collection>\n"
         "</VTKFile>\n";
  out.close();
  if (!out)
  {
    throw std::runtime_error("cannot write " + Quoted(pvd));
  }
}

void WriteMesh(vtkPolyData* mesh, const fs::path& file, MessageLog* log)
{
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(file.string().c_str());
  // Binary data inline (zlib, base64), not appended: VTK < 9.3.1 cannot read appended data with
  // current expat libraries (see AppendedDataHint), and these files are meant to be read back.
  writer->SetDataModeToBinary();
  if (!writer->Write() || log->HasErrors())
  {
    throw std::runtime_error(log->Take("cannot write " + Quoted(file)));
  }
}

/// Progress on stderr: on a terminal a counter rewritten in place (`\r`), otherwise a line every
/// 10%; nothing when quiet.
class Progress
{
public:
  Progress(bool quiet, std::string label, std::size_t total)
    : Enabled(!quiet)
    , Terminal(surftrack_isatty(surftrack_fileno(stderr)) != 0)
    , Label(std::move(label))
    , Total(std::max<std::size_t>(total, 1))
  {
  }

  void Update(std::size_t done)
  {
    if (!this->Enabled)
    {
      return;
    }
    const int percent = static_cast<int>(100 * done / this->Total);
    if (this->Terminal)
    {
      std::cerr << "\rsurftrack: " << this->Label << ": frame " << done << "/" << this->Total
                << " (" << percent << "%)" << (done == this->Total ? "\n" : "") << std::flush;
    }
    else if (percent / 10 > this->LastDecile || done == this->Total)
    {
      this->LastDecile = percent / 10;
      std::cerr << "surftrack: " << this->Label << ": " << percent << "% (" << done << "/"
                << this->Total << " frames)\n";
    }
  }

private:
  bool Enabled;
  bool Terminal;
  std::string Label;
  std::size_t Total;
  int LastDecile = 0;
};

//------------------------------------------------------------------------------
// Tracking.

/// The pipeline upstream of the tracker: the field series and the optional initial mesh.
struct Inputs
{
  vtkSmartPointer<vtkAlgorithm> Field;
  vtkSmartPointer<vtkPolyData> Surface;       // null: contour the first frame
  vtkSmartPointer<vtkPaperSceneSource> Scene; // scene mode only: the exact motion
  std::vector<fs::path> Files;                // every input file, never to be overwritten
};

Inputs MakeInputs(const Options& o)
{
  Inputs inputs;
  if (o.Scene >= 0)
  {
    inputs.Scene = vtkSmartPointer<vtkPaperSceneSource>::New();
    inputs.Scene->SetScene(o.Scene);
    inputs.Scene->SetRevolutions(o.Revolutions);
    inputs.Scene->SetFramesPerRevolution(o.FramesPerRevolution);
    auto field = vtkSmartPointer<vtkMetaballField>::New();
    double bounds[6];
    inputs.Scene->GetSuggestedBounds(bounds);
    field->SetModelBounds(bounds);
    field->SetThreshold(inputs.Scene->GetSuggestedThreshold());
    field->SetSampleDimensions(o.Grid, o.Grid, o.Grid);
    field->SetInputConnection(inputs.Scene->GetOutputPort());
    inputs.Field = field;
  }
  else
  {
    std::vector<Frame> frames = ReadCollection(o.Series);
    inputs.Files.push_back(o.Series);
    for (const Frame& frame : frames)
    {
      inputs.Files.push_back(frame.File);
    }
    auto reader = vtkSmartPointer<FrameSeriesReader>::New();
    reader->SetFrames(std::move(frames));
    reader->SetArrayName(o.ArrayName);
    inputs.Field = reader;
  }
  if (!o.Surface.empty())
  {
    std::error_code ec;
    if (!fs::is_regular_file(o.Surface, ec))
    {
      throw std::runtime_error("cannot read the surface " + Quoted(o.Surface) + ": no such file");
    }
    vtkNew<vtkXMLPolyDataReader> reader;
    const std::string error = ReadXMLFile(reader.Get(), o.Surface);
    if (!error.empty())
    {
      throw std::runtime_error(error);
    }
    inputs.Surface = reader->GetOutput();
    inputs.Files.push_back(o.Surface);
  }
  return inputs;
}

vtkSmartPointer<vtkSurfaceTracker> MakeTracker(const Options& o, int method, const Inputs& inputs)
{
  auto tracker = vtkSmartPointer<vtkSurfaceTracker>::New();
  tracker->SetInputConnection(0, inputs.Field->GetOutputPort());
  if (inputs.Surface)
  {
    tracker->SetSurfaceData(inputs.Surface);
  }
  if (!o.ArrayName.empty())
  {
    tracker->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, o.ArrayName.c_str());
  }
  tracker->SetVelocityMethod(method);
  tracker->SetCurvatureFormula(o.Formula);
  tracker->SetIsoValue(o.Iso);
  tracker->SetLevelSetWeight(o.LevelSetWeight);
  tracker->SetTotalVelocityWeight(o.TotalVelocityWeight);
  tracker->SetCurvatureWeight(o.CurvatureWeight);
  tracker->SetSingularValueThreshold(o.SingularThreshold);
  tracker->SetNeighbourhoodRadius(o.NeighbourhoodRadius);
  tracker->SetCompletionThreshold(o.CompletionThreshold);
  tracker->SetRigidDamping(o.RigidDamping);
  tracker->SetFairingIterations(o.FairingIterations);
  tracker->SetFairingStiffness(o.FairingStiffness);
  tracker->SetAdaptiveStiffness(o.AdaptiveStiffness);
  if (std::isfinite(o.StartTime))
  {
    tracker->SetStartTime(o.StartTime);
  }
  return tracker;
}

/// The tracker's time steps (from the start time on), by an information pass.
std::vector<double> TimeSteps(vtkSurfaceTracker* tracker, MessageLog* log)
{
  tracker->UpdateInformation();
  if (log->HasErrors())
  {
    throw std::runtime_error(log->Take(""));
  }
  vtkInformation* info = tracker->GetOutputInformation(0);
  if (!info->Has(SDDP::TIME_STEPS()) || info->Length(SDDP::TIME_STEPS()) == 0)
  {
    throw std::runtime_error("the field series has no time steps");
  }
  const double* t = info->Get(SDDP::TIME_STEPS());
  return { t, t + info->Length(SDDP::TIME_STEPS()) };
}

/// What one method's run gives; errors in % of the scene's ball radius.
struct Result
{
  int Method = 0;
  vtkIdType Vertices = 0;
  std::size_t Frames = 0;
  std::size_t Written = 0;
  double StepMilliseconds = 0; // total over the steps (frames after the first)
  bool HasError = false;
  double FinalMeanError = 0;
  double FinalMaxError = 0;
  double MeanOverFrames = 0; // per-frame mean error averaged over the frames after the first
  fs::path Collection;

  std::size_t Steps() const { return this->Frames > 0 ? this->Frames - 1 : 0; }
  double MillisecondsPerStep() const
  {
    return this->Steps() ? this->StepMilliseconds / this->Steps() : 0.0;
  }
};

/// Distance of each vertex from its exact position: the material points of the start mesh
/// `material` (positions at time 0) moved by the scene's rigid motion to time t. Adds the point
/// array ExactPositionError (scene length units) to `mesh`; returns its mean and max.
std::pair<double, double> ExactPositionError(
  vtkPaperSceneSource* scene, vtkPoints* material, double t, vtkPolyData* mesh)
{
  vtkNew<vtkPoints> exact;
  exact->SetDataTypeToDouble();
  scene->TransformPoints(t, material, exact);
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> error;
  error->SetName("ExactPositionError");
  error->SetNumberOfTuples(n);
  double sum = 0.0, max = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3], e[3];
    mesh->GetPoint(i, x);
    exact->GetPoint(i, e);
    const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, e));
    error->SetValue(i, d);
    sum += d;
    max = std::max(max, d);
  }
  mesh->GetPointData()->AddArray(error);
  return { n ? sum / n : 0.0, max };
}

/// The start mesh's points carried back to time 0 by the inverse rigid motion,
/// x0 = R(t0)^T (x(t0) - c(t0)), so that scene->TransformPoints(t, ...) gives exact positions.
vtkSmartPointer<vtkPoints> MaterialPoints(vtkPaperSceneSource* scene, double t0, vtkPolyData* mesh)
{
  double R[9], c[3];
  scene->GetRigidMotion(t0, R, c);
  auto material = vtkSmartPointer<vtkPoints>::New();
  material->SetDataTypeToDouble();
  material->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3], x0[3];
    mesh->GetPoint(i, x);
    for (int j = 0; j < 3; ++j)
    {
      x0[j] = R[0 + j] * (x[0] - c[0]) + R[3 + j] * (x[1] - c[1]) + R[6 + j] * (x[2] - c[2]);
    }
    material->SetPoint(i, x0);
  }
  return material;
}

Result Track(const Options& o, int method, const Inputs& inputs, const Plan& plan, MessageLog* log)
{
  Result result;
  result.Method = method;
  const fs::path folder = MethodFolder(o, method);
  CreateFolder(folder);
  vtkSmartPointer<vtkSurfaceTracker> tracker = MakeTracker(o, method, inputs);
  const double ballRadius = inputs.Scene ? inputs.Scene->GetBallRadius() : 1.0;
  vtkSmartPointer<vtkPoints> material;
  double sumOfMeans = 0.0;
  std::vector<std::pair<double, fs::path>> written;
  Progress progress(o.Quiet, MethodName(method), plan.Times.size());

  for (std::size_t k = 0; k < plan.Times.size(); ++k)
  {
    const double t = plan.Times[k];
    const auto start = std::chrono::steady_clock::now();
    const int ok = tracker->UpdateTimeStep(t);
    const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now() - start;
    if (!ok || log->HasErrors())
    {
      std::ostringstream context;
      context << "tracking failed at time " << t;
      throw std::runtime_error(log->Take(context.str()));
    }
    vtkPolyData* output = tracker->GetOutput();
    vtkDataArray* tracked = output->GetFieldData()->GetArray("TrackedTime");
    if (k == 0)
    {
      result.Vertices = output->GetNumberOfPoints();
      if (result.Vertices == 0)
      {
        std::ostringstream message;
        message << "nothing to track: no surface at iso value " << o.Iso << " at time " << t;
        throw std::runtime_error(message.str());
      }
      if (inputs.Scene)
      {
        material = MaterialPoints(inputs.Scene, t, output);
      }
    }
    else
    {
      result.StepMilliseconds += elapsed.count();
    }
    if (!tracked || std::abs(tracked->GetTuple1(0) - t) > TimeSlack(t))
    {
      std::ostringstream message;
      message << "tracking stopped before time " << t;
      throw std::runtime_error(message.str());
    }
    result.Frames = k + 1;

    vtkNew<vtkPolyData> mesh;
    mesh->ShallowCopy(output);
    if (material)
    {
      const auto error = ExactPositionError(inputs.Scene, material, t, mesh);
      result.HasError = true;
      result.FinalMeanError = 100.0 * error.first / ballRadius;
      result.FinalMaxError = 100.0 * error.second / ballRadius;
      sumOfMeans += k > 0 ? result.FinalMeanError : 0.0;
    }
    if (plan.Write[k])
    {
      WriteMesh(mesh, folder / MeshFileName(k), log);
      written.emplace_back(t, MeshFileName(k));
    }
    progress.Update(k + 1);
  }
  result.MeanOverFrames = result.Steps() ? sumOfMeans / result.Steps() : 0.0;
  result.Written = written.size();
  result.Collection = folder / "tracked.pvd";
  WriteCollection(result.Collection, written);
  return result;
}

//------------------------------------------------------------------------------
// Summary.

void PrintSummary(const Options& o, const Plan& plan, const std::vector<Result>& results)
{
  std::cout << std::fixed;
  for (const Result& r : results)
  {
    std::cout << "method " << MethodName(r.Method);
    if (r.Method == vtkSurfaceTracker::CURVATURE_INVARIANCE)
    {
      std::cout << " (formula " << NameOf(FormulaNames, o.Formula) << ")";
    }
    std::cout << "\n  vertices           " << r.Vertices << "\n  frames tracked     " << r.Frames
              << std::setprecision(6) << std::defaultfloat << " (t = " << plan.Times.front()
              << " to " << plan.Times.back() << "), " << r.Written << " written"
              << "\n  time per step      " << std::fixed << std::setprecision(3);
    if (r.Steps())
    {
      std::cout << r.MillisecondsPerStep() << " ms (" << r.Steps() << " steps, "
                << vtkSMPTools::GetEstimatedNumberOfThreads() << " thread(s), "
                << vtkSMPTools::GetBackend() << ")";
    }
    else
    {
      std::cout << "- (a single frame)";
    }
    if (r.HasError)
    {
      std::cout << std::setprecision(4) << "\n  error at end       mean " << r.FinalMeanError
                << " %, max " << r.FinalMaxError << " % of the ball radius"
                << "\n  error over frames  mean " << r.MeanOverFrames << " % of the ball radius";
    }
    std::cout << "\n  output             " << r.Collection.string() << "\n";
  }
  if (results.size() > 1)
  {
    std::cout << "summary            " << (o.Output / "summary.csv").string() << "\n";
  }
}

void WriteSummaryTable(const fs::path& csv, const std::vector<Result>& results)
{
  std::ofstream out(csv);
  const bool errors = !results.empty() && results.front().HasError;
  out << "method,vertices,frames,ms_per_step"
      << (errors ? ",mean_error_pct,max_error_pct,mean_over_frames_pct" : "") << "\n";
  out << std::setprecision(8);
  for (const Result& r : results)
  {
    out << MethodName(r.Method) << "," << r.Vertices << "," << r.Frames << ",";
    if (r.Steps())
    {
      out << r.MillisecondsPerStep();
    }
    if (errors)
    {
      out << "," << r.FinalMeanError << "," << r.FinalMaxError << "," << r.MeanOverFrames;
    }
    out << "\n";
  }
  out.close();
  if (!out)
  {
    throw std::runtime_error("cannot write " + Quoted(csv));
  }
}

int Run(int argc, char* argv[], MessageLog* log)
{
  const Options o = ParseArguments(argc, argv);
  if (o.Help)
  {
    PrintUsage(std::cout);
    return 0;
  }
  log->Quiet = o.Quiet;
  if (o.Threads > 1)
  {
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(o.Threads);
  }
  else if (o.Threads == 1)
  {
    vtkSMPTools::SetBackend("Sequential");
  }

  const Inputs inputs = MakeInputs(o);
  const Plan plan = MakePlan(TimeSteps(MakeTracker(o, o.Methods.front(), inputs), log), o);
  CheckNoInputOverwritten(o, plan, inputs.Files);
  CreateFolder(o.Output);

  std::vector<Result> results;
  for (int method : o.Methods)
  {
    results.push_back(Track(o, method, inputs, plan, log));
  }
  if (results.size() > 1)
  {
    WriteSummaryTable(o.Output / "summary.csv", results);
  }
  PrintSummary(o, plan, results);
  return 0;
}
}

int main(int argc, char* argv[])
{
  // Every VTK message goes through the log: errors end the program with one line of our own.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<MessageLog> log;
  vtkOutputWindow::SetInstance(log);
  try
  {
    return Run(argc, argv, log);
  }
  catch (const UsageError& e)
  {
    std::cerr << "surftrack: error: " << e.what() << "\n"
              << "Run 'surftrack --help' for the options.\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "surftrack: error: " << e.what() << "\n";
    return 1;
  }
}
