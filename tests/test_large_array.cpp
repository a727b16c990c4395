// LargeArray (base/large_array.hpp): the vector of the per-set arrays. Its
// allocator must hand out blocks that hold what is written to them, big
// blocks aligned to a huge page, and take back both kinds (ASan/LSan builds
// check the pairing of allocate and deallocate).

#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <thread>
#include <vector>

#include "base/large_array.hpp"

using namespace fcregions;

TEST_CASE("LargeArray keeps its values across growth from small blocks to huge-page ones", "[large_array]") {
  LargeArray<std::uint64_t> a;
  // From one element to 4 MiB: every reallocation copies into the next
  // block, small ones and large ones alike.
  const std::size_t n = (std::size_t{4} << 20) / sizeof(std::uint64_t);
  for (std::size_t k = 0; k < n; ++k) a.push_back(k * 2654435761u);
  for (std::size_t k = 0; k < n; k += 4099) REQUIRE(a[k] == k * 2654435761u);
  CHECK(a.back() == (n - 1) * 2654435761u);
  CHECK(reinterpret_cast<std::uintptr_t>(a.data()) % kHugePageBytes == 0);
}

TEST_CASE("LargeArray's small blocks are ordinary and its copies equal", "[large_array]") {
  LargeArray<double> small(10, 1.5);
  LargeArray<double> large(kLargeArrayBytes / sizeof(double), 2.5);
  CHECK(reinterpret_cast<std::uintptr_t>(large.data()) % kHugePageBytes == 0);
  const LargeArray<double> copy = large;
  CHECK(copy == large);
  large.clear();
  large.shrink_to_fit();
  CHECK(small == LargeArray<double>(10, 1.5));
}

TEST_CASE("LargeArray reuses a big block its thread freed, and only of the same size", "[large_array]") {
  if (!kKeepsLargeBlocks) return;  // AddressSanitizer: nothing is kept
  large_blocks()->release();
  const std::size_t n = 3 * kHugePageBytes / sizeof(double);  // 6 MiB: kept when freed
  const void* first = nullptr;
  {
    LargeArray<double> a(n, 1.0);
    first = a.data();
  }
  CHECK(large_blocks()->kept() == 1);
  {
    LargeArray<double> b(n, 2.0);  // the same size: the block just freed, written afresh
    CHECK(b.data() == first);
    CHECK(b.front() == 2.0);
    CHECK(b.back() == 2.0);
    LargeArray<double> c(n, 3.0);  // the block is taken: another one
    CHECK(c.data() != first);
    CHECK(c.back() == 3.0);
    LargeArray<double> other(2 * kHugePageBytes / sizeof(double), 4.0);  // 4 MiB: another size never gets it
    CHECK(other.data() != first);
  }
  CHECK(large_blocks()->kept() == 3);
  large_blocks()->release();
  CHECK(large_blocks()->kept() == 0);
}

TEST_CASE("LargeArray keeps its middle-sized blocks apart from the big ones, in whole 64 KiB", "[large_array]") {
  if (!kKeepsLargeBlocks) return;
  kept_blocks()->release();
  large_blocks()->release();
  // 100 000 bytes: between kKeptFromBytes and kLargeArrayBytes, a block of 128 KiB.
  const std::size_t n = 100000 / sizeof(double);
  const void* first = nullptr;
  {
    LargeArray<double> a(n, 1.0);
    first = a.data();
  }
  CHECK(kept_blocks()->kept() == 1);
  CHECK(large_blocks()->kept() == 0);
  {
    LargeArray<double> b(n + 100, 2.0);  // the same 128 KiB: the block just freed, written afresh
    CHECK(b.data() == first);
    CHECK(b.back() == 2.0);
    LargeArray<double> c(n, 3.0);  // taken: another one
    CHECK(c.data() != first);
    LargeArray<double> other(kKeptFromBytes / sizeof(double) - 1, 4.0);  // below 64 KiB: not kept
  }
  CHECK(kept_blocks()->kept() == 2);
  kept_blocks()->release();
  CHECK(kept_blocks()->kept() == 0);
}

TEST_CASE("LargeBlocks keeps the last blocks freed, the oldest freed for a new one", "[large_array]") {
  if (!kKeepsLargeBlocks) return;
  LargeBlocks blocks;
  // A block beyond kKeptBlockBytes is not kept: its owner frees it.
  CHECK_FALSE(blocks.keep(nullptr, LargeBlocks::kKeptBlockBytes + kHugePageBytes));
  std::vector<void*> made;
  for (std::size_t k = 0; k < LargeBlocks::kKeptBlocks + 2; ++k) {
    made.push_back(std::malloc(16));  // stand-ins the cache may free
    REQUIRE(blocks.keep(made.back(), (k % 2 + 1) * kHugePageBytes));
  }
  CHECK(blocks.kept() == LargeBlocks::kKeptBlocks);  // the two oldest were freed
  CHECK(blocks.take(3 * kHugePageBytes) == nullptr);
  // The newest of a size first: made[9] (2 huge pages), then made[7], ...
  CHECK(blocks.take(2 * kHugePageBytes) == made[LargeBlocks::kKeptBlocks + 1]);
  CHECK(blocks.take(kHugePageBytes) == made[LargeBlocks::kKeptBlocks]);
  CHECK(blocks.take(2 * kHugePageBytes) == made[LargeBlocks::kKeptBlocks - 1]);
  std::free(made[LargeBlocks::kKeptBlocks + 1]);
  std::free(made[LargeBlocks::kKeptBlocks]);
  std::free(made[LargeBlocks::kKeptBlocks - 1]);
  CHECK(blocks.kept() == LargeBlocks::kKeptBlocks - 3);  // the rest freed with `blocks`
}

TEST_CASE("arrays freed after their thread's caches are gone go back to the system", "[large_array]") {
  // At a thread's end its caches are destroyed before the thread_local
  // objects made before them, whose arrays are then freed: into no cache.
  // A cache's own count and flag, stores the compiler dropped from its
  // destructor, had let such an array into the dead, full cache, which then
  // freed a block it had freed already (this crashed so; bench_global's
  // exit did).
  std::thread([] {
    struct Holder {
      std::vector<LargeArray<double>> arrays;
    };
    thread_local Holder holder;  // made before the caches: destroyed after them
    holder.arrays.reserve(2);
    {
      std::vector<LargeArray<double>> full;  // both caches full when these are freed
      for (std::size_t k = 0; k < LargeBlocks::kKeptBlocks; ++k) {
        full.emplace_back(200000 / sizeof(double), 1.0);
        full.emplace_back(3 * kHugePageBytes / sizeof(double), 1.0);
      }
    }
    CHECK(kept_blocks() != nullptr);
    CHECK(large_blocks() != nullptr);
    holder.arrays.emplace_back(70000 / sizeof(double), 2.0);  // other sizes: none taken from the caches
    holder.arrays.emplace_back(kHugePageBytes / sizeof(double), 2.0);
  }).join();
  SUCCEED("no block freed twice");
}
