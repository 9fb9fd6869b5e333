#ifndef vtkMetaballField_h
#define vtkMetaballField_h
#include "SurfaceTrackingFiltersModule.h"
#include "vtkImageAlgorithm.h"
class SURFACETRACKINGFILTERS_EXPORT vtkMetaballField : public vtkImageAlgorithm
{
public:
  static vtkMetaballField* New();
  vtkTypeMacro(vtkMetaballField, vtkImageAlgorithm);
protected:
  vtkMetaballField() = default;
  ~vtkMetaballField() override = default;
private:
  vtkMetaballField(const vtkMetaballField&) = delete;
  void operator=(const vtkMetaballField&) = delete;
};
#endif
