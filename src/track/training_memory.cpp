#include "track/training_memory.h"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace face {

bool keep_freed_training_memory() {
#if defined(__GLIBC__)
  // Blocks up to 32 MB (glibc's own ceiling for its adaptive threshold) come
  // from the heap, and the heap keeps up to 64 MB free at its top.
  constexpr int kMmapThreshold = 32 << 20;
  constexpr int kTrimThreshold = 64 << 20;
  return mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1 && mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
#else
  return false;
#endif
}

}  // namespace face
