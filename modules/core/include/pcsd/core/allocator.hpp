#pragma once
/// Allocator settings for the programs that run the pipeline (the CLI, the benchmarks).

#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace pcsd {

/// Every group allocates and frees a working set of a few hundred kilobytes (its collaborative patch,
/// the Lanczos basis, the kNN graph), thousands of times per second per thread. glibc returns the free
/// top of a heap to the kernel once it exceeds 128 KB and serves blocks above a threshold that adapts
/// as they are freed by mmap, so the next group page-faults its memory back in: 8% of a one-thread
/// fandisk run's samples were in the kernel (1.3·10⁵ page faults). Keeping up to 64 MB of free heap
/// per arena, and serving blocks below 4 MB from it, removes that for a megabyte or two of peak memory
/// (fandisk 52 → 54 MB, 10⁵ elephant samples 70.8 → 72.1 MB, both at 2 threads). Results are
/// unchanged: only where memory comes from changes (docs/performance.md).
inline void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 4 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

}  // namespace pcsd
