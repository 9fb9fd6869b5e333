/**
 * SceneField: a paper scene and the metaball field sampled from it, wired as every program
 * uses them: vtkPaperSceneSource -> vtkMetaballField on grid^3 points over the scene's suggested
 * bounds, with its suggested threshold (the surface is f = 0).
 */
#ifndef SurfaceTracking_SceneField_h
#define SurfaceTracking_SceneField_h

#include "vtkMetaballField.h"
#include "vtkPaperSceneSource.h"
#include "vtkSmartPointer.h"

namespace surftrack_common
{
struct SceneField
{
  vtkSmartPointer<vtkPaperSceneSource> Scene;
  vtkSmartPointer<vtkMetaballField> Field; ///< its model bounds are the scene's suggested ones
};

/// `scene`: a vtkPaperSceneSource::SceneType.
SceneField MakeSceneField(int scene, double revolutions, int framesPerRevolution, int grid);
}

#endif
