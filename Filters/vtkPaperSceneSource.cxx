#include "vtkPaperSceneSource.h"
#include "vtkObjectFactory.h"
vtkStandardNewMacro(vtkPaperSceneSource);
