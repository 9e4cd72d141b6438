#include "long_run_memory.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace busboy {

void keepLargeBuffersMapped() {
#if defined(__GLIBC__)
  constexpr int kThresholdBytes = 1 << 20;
  // Setting it also turns the dynamic raising off (mallopt(3)).
  (void)mallopt(M_MMAP_THRESHOLD, kThresholdBytes);
#endif
}

}  // namespace busboy
