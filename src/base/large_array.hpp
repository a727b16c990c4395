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
// unknown, the block is ordinary memory. Blocks from kKeptFromBytes are
// ordinary memory, below it plain operator new. A thread keeps the last
// few big blocks it freed, and apart from them the last few middle-sized
// ones, for its next arrays of the same size (LargeBlocks, below).

#include <algorithm>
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

// Whole huge pages for `bytes`.
inline std::size_t huge_pages_for(std::size_t bytes) {
  return (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
}

// Blocks from kKeptFromBytes up to kLargeArrayBytes are ordinary memory,
// in whole kKeptFromBytes, and are kept too (kept_blocks): malloc gives a
// block that large from the top of the heap or its own mapping and returns
// it to the system when freed, so a solve that made its arrays afresh paid
// their pages' faults every time (41 % of a solve of the regular 24-gon with
// a finger on every edge at mu = tan(pi / 24), whose three arrays of rows
// take 74 to 223 KB: 708 us).
inline constexpr std::size_t kKeptFromBytes = std::size_t{1} << 16;
inline std::size_t kept_blocks_for(std::size_t bytes) {
  return (bytes + kKeptFromBytes - 1) / kKeptFromBytes * kKeptFromBytes;
}

// The large blocks a thread freed last, kept for its next arrays of the
// same size: a solve makes its arrays afresh, and a fresh block costs its
// pages' faults and zeroing again (a third of global's CPU on the
// frictionless 64-finger bench instance when called in a loop, as a grasp
// library's generation does: 2 MiB zeroed a page, and the unmap). The last
// kKeptBlocks blocks of at most kKeptBlockBytes each are kept, the oldest
// freed when another comes (64 MiB a thread at worst; the arrays of a
// 64-finger hand with friction take 2 to 6 MiB each); they are freed when
// the thread ends. Under AddressSanitizer nothing is kept, so that a use of
// a freed array is still caught.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kKeepsLargeBlocks = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kKeepsLargeBlocks = false;
#else
inline constexpr bool kKeepsLargeBlocks = true;
#endif
#else
inline constexpr bool kKeepsLargeBlocks = true;
#endif

class LargeBlocks {
 public:
  static constexpr std::size_t kKeptBlocks = 8;
  static constexpr std::size_t kKeptBlockBytes = std::size_t{8} << 20;

  LargeBlocks() = default;
  // A thread's cache: `*gone` is set when it is destroyed.
  explicit LargeBlocks(bool* gone) : gone_(gone) {}
  LargeBlocks(const LargeBlocks&) = delete;
  LargeBlocks& operator=(const LargeBlocks&) = delete;
  // Frees what is kept. The flag is another object's, a plain bool that
  // outlives this one: a store to this object's own members here is one
  // the compiler may drop (the object is dead after it), and a flag of its
  // own had so been lost: an array freed after the thread's cache (a
  // static's, at exit) was kept in the dead cache, which freed a block it
  // had already freed (a double free at the exit of bench_global).
  ~LargeBlocks() {
    release();
    if (gone_) *gone_ = true;
  }

  // The kept block of exactly `bytes` (whole huge pages, or whole
  // kKeptFromBytes below kLargeArrayBytes) freed last, or null.
  void* take(std::size_t bytes) {
    for (std::size_t k = count_; k-- > 0;)
      if (blocks_[k].bytes == bytes) {
        void* data = blocks_[k].data;
        std::copy(blocks_ + k + 1, blocks_ + count_, blocks_ + k);  // the rest keep their age order
        --count_;
        return data;
      }
    return nullptr;
  }
  // Whether the block is kept (else the caller frees it); when kKeptBlocks
  // are, the oldest is freed for it.
  bool keep(void* data, std::size_t bytes) {
    if (!kKeepsLargeBlocks || bytes > kKeptBlockBytes) return false;
    if (count_ == kKeptBlocks) {
      std::free(blocks_[0].data);
      std::copy(blocks_ + 1, blocks_ + count_, blocks_);
      --count_;
    }
    blocks_[count_++] = {data, bytes};
    return true;
  }
  // Frees every kept block.
  void release() {
    for (std::size_t k = 0; k < count_; ++k) std::free(blocks_[k].data);
    count_ = 0;
  }
  std::size_t kept() const { return count_; }

 private:
  struct Block {
    void* data;
    std::size_t bytes;
  };
  Block blocks_[kKeptBlocks] = {};
  std::size_t count_ = 0;
  bool* gone_ = nullptr;
};

// This thread's cache of big blocks; null once it is destroyed (the
// thread is ending): a block freed then goes straight back to the system.
inline LargeBlocks* large_blocks() {
  thread_local bool gone = false;
  thread_local LargeBlocks blocks(&gone);
  return gone ? nullptr : &blocks;
}

// The blocks from kKeptFromBytes up to kLargeArrayBytes a thread freed
// last, kept apart from the large ones so that neither pushes the other
// out (a solve makes a few of each); null likewise.
inline LargeBlocks* kept_blocks() {
  thread_local bool gone = false;
  thread_local LargeBlocks blocks(&gone);
  return gone ? nullptr : &blocks;
}

template <class T>
struct LargeArrayAllocator {
  using value_type = T;

  LargeArrayAllocator() = default;
  template <class U>
  LargeArrayAllocator(const LargeArrayAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > (SIZE_MAX - kHugePageBytes) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kKeptFromBytes) return static_cast<T*>(::operator new(bytes));
    if (bytes < kLargeArrayBytes) {
      const std::size_t rounded = kept_blocks_for(bytes);
      LargeBlocks* cache = kept_blocks();
      if (void* kept = cache ? cache->take(rounded) : nullptr) return static_cast<T*>(kept);
      void* block = std::malloc(rounded);
      if (!block) throw std::bad_alloc();
      return static_cast<T*>(block);
    }
    const std::size_t rounded = huge_pages_for(bytes);
    LargeBlocks* cache = large_blocks();
    if (void* kept = cache ? cache->take(rounded) : nullptr) return static_cast<T*>(kept);
    void* block = std::aligned_alloc(kHugePageBytes, rounded);
    if (!block) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
    madvise(block, rounded, MADV_HUGEPAGE);  // a hint: refused, the pages are ordinary ones
#endif
    return static_cast<T*>(block);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kKeptFromBytes) {
      ::operator delete(p);
      return;
    }
    const bool middle = bytes < kLargeArrayBytes;
    LargeBlocks* cache = middle ? kept_blocks() : large_blocks();
    if (!cache || !cache->keep(p, middle ? kept_blocks_for(bytes) : huge_pages_for(bytes))) std::free(p);
  }

  friend bool operator==(const LargeArrayAllocator&, const LargeArrayAllocator&) { return true; }
  friend bool operator!=(const LargeArrayAllocator&, const LargeArrayAllocator&) { return false; }
};

template <class T>
using LargeArray = std::vector<T, LargeArrayAllocator<T>>;

}  // namespace fcregions
