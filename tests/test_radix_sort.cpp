// radix_sort (base/radix_sort.hpp): a stable sort by a 64-bit key. global's
// bound order sorts by set, then by a bound's bits, and must give exactly the
// sequence of a comparison sort under (descending bound, ascending set).

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "base/large_array.hpp"
#include "base/radix_sort.hpp"

using namespace fcregions;

namespace {

struct Item {
  std::size_t set;
  double bound;
};

std::uint64_t descending_bits(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return ~bits;
}

}  // namespace

TEST_CASE("radix_sort by set then by bound is the order of descending bounds, ties by ascending set",
          "[radix_sort]") {
  std::mt19937_64 random(32);
  for (const std::size_t n : {0, 1, 2, 7, 1000, 90000}) {
    LargeArray<Item> items;
    // Few distinct bounds (many ties, as on symmetric hands), spread over
    // exponents, with +inf and subnormals; sets distinct, in scrambled order.
    std::vector<double> values = {1e-310, 5e-324, 0.25, 0.5, 0.75, 1.0, 3.0, 1e300,
                                  std::numeric_limits<double>::infinity()};
    for (std::size_t k = 0; k < 40; ++k) values.push_back(std::ldexp(1.0 + k / 64.0, static_cast<int>(k % 9) - 4));
    for (std::size_t k = 0; k < n; ++k) items.push_back({k * 2654435761u % (4 * n + 1), values[random() % values.size()]});
    std::shuffle(items.begin(), items.end(), random);
    LargeArray<Item> expected = items;
    std::sort(expected.begin(), expected.end(), [](const Item& a, const Item& b) {
      return a.bound > b.bound || (a.bound == b.bound && a.set < b.set);
    });
    LargeArray<Item> scratch;
    radix_sort(items, scratch, [](const Item& c) { return static_cast<std::uint64_t>(c.set); });
    radix_sort(items, scratch, [](const Item& c) { return descending_bits(c.bound); });
    REQUIRE(items.size() == expected.size());
    for (std::size_t k = 0; k < n; ++k) {
      CAPTURE(n, k);
      REQUIRE(items[k].set == expected[k].set);
      REQUIRE(items[k].bound == expected[k].bound);
    }
  }
}

TEST_CASE("radix_sort is stable and handles keys that share every digit but the top one", "[radix_sort]") {
  std::vector<std::pair<std::uint64_t, int>> items, scratch;
  for (int k = 0; k < 500; ++k) items.push_back({(static_cast<std::uint64_t>(k % 3) << 62) | 12345, k});
  radix_sort(items, scratch, [](const std::pair<std::uint64_t, int>& p) { return p.first; });
  for (std::size_t k = 1; k < items.size(); ++k) {
    REQUIRE(items[k - 1].first <= items[k].first);
    if (items[k - 1].first == items[k].first) REQUIRE(items[k - 1].second < items[k].second);
  }
}
