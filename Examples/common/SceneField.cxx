#include "SceneField.h"

namespace surftrack_common
{
SceneField MakeSceneField(int scene, double revolutions, int framesPerRevolution, int grid)
{
  SceneField wired;
  wired.Scene = vtkSmartPointer<vtkPaperSceneSource>::New();
  wired.Scene->SetScene(scene);
  wired.Scene->SetRevolutions(revolutions);
  wired.Scene->SetFramesPerRevolution(framesPerRevolution);
  wired.Field = vtkSmartPointer<vtkMetaballField>::New();
  double bounds[6];
  wired.Scene->GetSuggestedBounds(bounds);
  wired.Field->SetModelBounds(bounds);
  wired.Field->SetThreshold(wired.Scene->GetSuggestedThreshold());
  wired.Field->SetSampleDimensions(grid, grid, grid);
  wired.Field->SetInputConnection(wired.Scene->GetOutputPort());
  return wired;
}
}
