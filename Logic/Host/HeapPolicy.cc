#include "Host/HeapPolicy.h"

#include <malloc.h>

namespace emtrust {

void KeepLargeBlocksInTheHeap() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

void ReturnFreeHeapPages() { malloc_trim(0); }

}  // namespace emtrust
