// SurfaceTracking core: how the numerics run loops in parallel without depending on VTK.
// The VTK adapter passes a ParallelFor that calls vtkSMPTools::For; the default runs serially.
// Every parallel loop in the core writes only its own elements, so results do not depend on the
// thread count.
#ifndef SurfaceTracking_Parallel_h
#define SurfaceTracking_Parallel_h

#include <cstddef>
#include <functional>

namespace surftrack
{
/// Calls body(begin, end) over sub-ranges that cover [0, n) once.
using ParallelFor =
  std::function<void(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body)>;

inline void SerialFor(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body)
{
  body(0, n);
}
}

#endif
