#ifndef vtkPaperSceneSource_h
#define vtkPaperSceneSource_h
#include "SurfaceTrackingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
class SURFACETRACKINGFILTERS_EXPORT vtkPaperSceneSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPaperSceneSource* New();
  vtkTypeMacro(vtkPaperSceneSource, vtkPolyDataAlgorithm);
protected:
  vtkPaperSceneSource() = default;
  ~vtkPaperSceneSource() override = default;
private:
  vtkPaperSceneSource(const vtkPaperSceneSource&) = delete;
  void operator=(const vtkPaperSceneSource&) = delete;
};
#endif
