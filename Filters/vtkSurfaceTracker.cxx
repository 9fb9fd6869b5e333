#include "vtkSurfaceTracker.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkSurfaceTracker);
