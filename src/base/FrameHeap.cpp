#include "base/FrameHeap.h"

#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rglvtk {

void keepFrameHeap() {
#if defined(__GLIBC__)
  static std::once_flag once;
  std::call_once(once, [] {
    // glibc's largest dynamic trim threshold (2 x DEFAULT_MMAP_THRESHOLD_MAX
    // on 64-bit systems), and the mmap() threshold glibc pairs with it: set
    // together, the process is where glibc's own adjustment ends in a session
    // that has freed a large vector, so R's vectors are allocated as there.
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
  });
#endif
}

}  // namespace rglvtk
