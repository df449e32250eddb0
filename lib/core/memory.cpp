#include "core/memory.hpp"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pum {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  // Setting either also switches off glibc's dynamic adjustment of both (mallopt(3)).
  const bool mmap = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
  const bool trim = mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
  return mmap && trim;
#else
  return false;
#endif
}

}  // namespace pum
