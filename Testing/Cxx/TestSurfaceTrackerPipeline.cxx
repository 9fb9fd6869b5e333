// vtkSurfaceTracker from C++, as a C++ user links the module: the paper's translating ball,
// tracked step by step with UpdateTimeStep; the error against the exact motion stays a small
// fraction of the grid spacing, and every output array is there.
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkMetaballField.h"
#include "vtkNew.h"
#include "vtkPaperSceneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSurfaceTracker.h"

#include <cmath>
#include <cstdio>

int main()
{
  vtkNew<vtkPaperSceneSource> scene;
  scene->SetSceneToTranslation();
  scene->SetFramesPerRevolution(40);
  scene->SetRevolutions(0.5);
  vtkNew<vtkMetaballField> field;
  field->SetInputConnection(scene->GetOutputPort());
  double bounds[6];
  scene->GetSuggestedBounds(bounds);
  field->SetModelBounds(bounds);
  field->SetSampleDimensions(40, 40, 40);
  field->SetThreshold(scene->GetSuggestedThreshold());
  vtkNew<vtkSurfaceTracker> tracker;
  tracker->SetInputConnection(field->GetOutputPort());

  tracker->UpdateTimeStep(0.0);
  vtkNew<vtkPoints> initial;
  initial->DeepCopy(tracker->GetOutput()->GetPoints());
  const double spacing = (bounds[1] - bounds[0]) / 39.0;
  int failures = 0;
  double worst = 0.0;
  for (int k = 1; k <= 20; ++k)
  {
    const double t = k / 40.0;
    tracker->UpdateTimeStep(t);
    vtkPolyData* out = tracker->GetOutput();
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      double x0[3], exact[3], x[3];
      initial->GetPoint(i, x0);
      scene->TransformPoint(t, x0, exact);
      out->GetPoint(i, x);
      worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, exact)));
    }
  }
  vtkPolyData* out = tracker->GetOutput();
  for (const char* name : { "Velocity", "NormalSpeed", "Residual", "Determinacy", "SurfaceDistance",
         "FairingDisplacement", "Displacement", "Status" })
  {
    if (!out->GetPointData()->GetArray(name))
    {
      std::printf("FAIL: missing output array %s\n", name);
      ++failures;
    }
  }
  std::printf("translation, 20 steps, %lld vertices: max error %.2e = %.4f grid spacings\n",
    static_cast<long long>(out->GetNumberOfPoints()), worst, worst / spacing);
  if (!(worst < 0.05 * spacing))
  {
    std::printf("FAIL: max error above 0.05 grid spacing\n");
    ++failures;
  }
  if (tracker->GetCachedTimeIndex() != 20)
  {
    std::printf("FAIL: cached time index %d, expected 20\n", tracker->GetCachedTimeIndex());
    ++failures;
  }
  return failures ? 1 : 0;
}
