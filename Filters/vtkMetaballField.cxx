#include "vtkMetaballField.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkMetaballField);
