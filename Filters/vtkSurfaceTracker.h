#ifndef vtkSurfaceTracker_h
#define vtkSurfaceTracker_h
#include "SurfaceTrackingFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"
class SURFACETRACKINGFILTERS_EXPORT vtkSurfaceTracker : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfaceTracker* New();
  vtkTypeMacro(vtkSurfaceTracker, vtkPolyDataAlgorithm);
protected:
  vtkSurfaceTracker() = default;
  ~vtkSurfaceTracker() override = default;
private:
  vtkSurfaceTracker(const vtkSurfaceTracker&) = delete;
  void operator=(const vtkSurfaceTracker&) = delete;
};
#endif
