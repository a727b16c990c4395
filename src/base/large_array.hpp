#pragma once
// LargeArray<T>: a std::vector for the per-set arrays (one entry for each
// minimal dependent set: 87 360 of them on a 64-finger hand with friction,
// megabytes an array), whose big blocks are backed by transparent huge
// pages where the system offers them.
//
// Why: such an array is written once, right after it is allocated, and
// every fresh 4 KiB page costs a page fault on first touch. On the 64-finger
// bench instances those faults were a third of `global`'s CPU time (perf:
// about 6 800 minor faults a CLI solve before these arrays, 500 after). A
// block of kLargeArrayBytes or more is therefore rounded up to whole huge
// pages, aligned to one and marked MADV_HUGEPAGE (Linux), so that it faults
// in 2 MiB at a time. The hint changes no value: where it is refused or
// unknown, the block is ordinary memory. Smaller blocks are plain
// operator new.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace fcregions {

// The size of a transparent huge page on x86-64 and most arm64 kernels; on
// others the alignment is merely larger than needed.
inline constexpr std::size_t kHugePageBytes = std::size_t{1} << 21;
// Blocks from a quarter of a huge page on take whole huge pages: zeroing
// the 2 MiB page costs less than the 128 or more faults of 4 KiB pages
// (measured: growing's two arrays of 0.7 MB, one double a set, were a third
// of its time at 87 360 sets in ordinary pages); a much smaller block
// would zero far more memory than it uses.
inline constexpr std::size_t kLargeArrayBytes = kHugePageBytes / 4;

template <class T>
struct LargeArrayAllocator {
  using value_type = T;

  LargeArrayAllocator() = default;
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > (SIZE_MAX - kHugePageBytes) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeArrayBytes) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* block = std::aligned_alloc(kHugePageBytes, rounded);
    if (!block) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
    madvise(block, rounded, MADV_HUGEPAGE);  // a hint: refused, the pages are ordinary ones
#endif
    return static_cast<T*>(block);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kLargeArrayBytes)
      ::operator delete(p);
    else
      std::free(p);
  }

  friend bool operator==(const LargeArrayAllocator&, const LargeArrayAllocator&) { return true; }
  friend bool operator!=(const LargeArrayAllocator&, const LargeArrayAllocator&) { return false; }
};

template <class T>
using LargeArray = std::vector<T, LargeArrayAllocator<T>>;

}  // namespace fcregions
