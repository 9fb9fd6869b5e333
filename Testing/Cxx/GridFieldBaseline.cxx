// GridField compiled a second time, for the baseline instruction set only and in a namespace of
// its own (surftrack_baseline), for TestCoreDispatch to compare with the library's dispatched
// evaluation.
#define SURFTRACK_NO_TARGET_CLONES
#define surftrack surftrack_baseline
#include "GridField.cxx"
