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
