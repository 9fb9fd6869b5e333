// surftrack_benchmark: the scenes, their precomputed frames and the initial mesh.
//
// A configuration is a scene sampled on a grid:
//  - "rotation": the paper's three-ball rotation (vtkPaperSceneSource ROTATION, 120 frames per
//    revolution) through vtkMetaballField, on N^3 points over the scene's suggested bounds;
//  - "balls": BallCount metaballs at deterministic places, each moving smoothly on its own
//    (a sinusoid of amplitude <= 0.3 sigma, period 1 = 120 frames), through vtkMetaballField.
// "-wide" keeps the grid spacing of N^3 and adds N/2 samples on every side (a 2N^3 grid): the
// same surface, hence the same Flying Edges mesh, on a grid with 8 times the points.
#ifndef SurfaceTracking_BenchmarkScenes_h
#define SurfaceTracking_BenchmarkScenes_h

#include "GridField.h"

#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkImageData;

namespace surftrack_benchmark
{
/// Number of metaballs of the "balls" scene.
constexpr int BallCount = 100;
/// Frames per unit time of both scenes (the paper's 120 per revolution).
constexpr int FramesPerUnitTime = 120;

struct SceneConfig
{
  std::string name;  ///< e.g. "rotation-128", "balls-256", "rotation-128-wide"
  std::string scene; ///< "rotation" or "balls"
  int grid = 64;     ///< samples per axis over the scene's own box
  int pad = 0;       ///< extra samples on each side at the same spacing ("-wide": grid / 2)
  int Dimension() const { return this->grid + 2 * this->pad; }
};

/// Parses "SCENE-N" or "SCENE-N-wide"; false when the name is not one of those.
bool ParseConfig(const std::string& name, SceneConfig& config);

/// The field at frames k = 0 .. count-1 (times k / FramesPerUnitTime), surface f = 0.
struct Frames
{
  std::vector<surftrack::GridField> fields;
  std::vector<double> times;
  double MegaBytes() const;
};

/// Samples frames first .. first+count-1 and appends them (vtkMetaballField, vtkSMPTools with
/// the current backend).
void AppendFrames(const SceneConfig& config, int first, int count, Frames& frames);

/// A vtkImageData viewing the field's samples (no copy: the field must outlive it), point
/// scalars named "Metaball".
vtkSmartPointer<vtkImageData> WrapAsImage(const surftrack::GridField& field);

/// The Flying Edges contour f = 0 of the field, as the tracker's initial mesh (vtkSurfaceTracker's
/// own, without a surface input).
void ContourMesh(const surftrack::GridField& field, std::vector<surftrack::Vec3>& points,
  std::vector<std::array<int, 3>>& triangles);
}

#endif
