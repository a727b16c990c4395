// LargeArray (base/large_array.hpp): the vector of the per-set arrays. Its
// allocator must hand out blocks that hold what is written to them, big
// blocks aligned to a huge page, and take back both kinds (ASan/LSan builds
// check the pairing of allocate and deallocate).

#include <catch2/catch.hpp>
#include <cstdint>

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
  const std::size_t n = 3 * kHugePageBytes / sizeof(double);  // 6 MiB: kept when freed
  const void* first = nullptr;
  {
    LargeArray<double> a(n, 1.0);
    first = a.data();
  }
  {
    LargeArray<double> b(n, 2.0);  // the same size: the block just freed, written afresh
    CHECK(b.data() == first);
    CHECK(b.front() == 2.0);
    CHECK(b.back() == 2.0);
    LargeArray<double> c(n, 3.0);  // the block is taken: another one
    CHECK(c.data() != first);
    CHECK(c.back() == 3.0);
  }
  // A block beyond kKeptBlockBytes is freed, not kept; a different size
  // never gets a kept block.
  LargeBlocks blocks;
  CHECK_FALSE(blocks.keep(nullptr, LargeBlocks::kKeptBlockBytes + kHugePageBytes));
  int token = 0;
  for (std::size_t k = 0; k < LargeBlocks::kKeptBlocks; ++k) CHECK(blocks.keep(&token, kHugePageBytes));
  CHECK_FALSE(blocks.keep(&token, kHugePageBytes));  // full
  CHECK(blocks.take(2 * kHugePageBytes) == nullptr);
  for (std::size_t k = 0; k < LargeBlocks::kKeptBlocks; ++k) CHECK(blocks.take(kHugePageBytes) == &token);
  CHECK(blocks.take(kHugePageBytes) == nullptr);
}
