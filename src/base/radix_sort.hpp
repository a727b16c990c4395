#pragma once
// A stable sort of a large array by an unsigned 64-bit key (least
// significant digit radix sort): the per-set arrays' sort, where D is tens of
// thousands and a comparison sort's O(D log D) comparisons dominate.
//
// Why: global's bound order (global/global.cpp) sorts the sets it reads past
// its first pops; on the star family at N = 64 that is 81 440 candidates,
// and std::sort was 7 % of the CLI solve's CPU under perf. A radix sort
// reads the array a fixed number of times whatever the order of the keys.
//
// Stable: items of equal keys keep their order, so two sorts, by a minor key
// then by a major one, sort by the pair (major, minor). The result is
// unique for any strict total order expressed that way, hence the same
// sequence as any comparison sort under that order.
//
// Cost: one pass to count every digit's histogram, then one scatter pass
// per digit whose value is not the same in every item (a digit shared by
// all items, such as the high bits of small indices, moves nothing and is
// skipped); `scratch` takes the size of `items`.

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace fcregions {

// Digits of kRadixBits bits: 2^11 counters (16 KiB of size_t) per digit,
// within L1/L2, and 6 digits cover 64 bits.
inline constexpr unsigned kRadixBits = 11;
inline constexpr unsigned kRadixDigits = (64 + kRadixBits - 1) / kRadixBits;

// Sorts `items` ascending by key(item) (a std::uint64_t), stably. Array is a
// vector-like container (data(), size(), resize()).
template <class Array, class Key>
void radix_sort(Array& items, Array& scratch, Key key) {
  constexpr std::size_t buckets = std::size_t{1} << kRadixBits;
  constexpr std::uint64_t mask = buckets - 1;
  const std::size_t n = items.size();
  if (n < 2) return;
  std::array<std::array<std::size_t, buckets>, kRadixDigits> count{};
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t x = key(items[k]);
    for (unsigned d = 0; d < kRadixDigits; ++d) ++count[d][(x >> (d * kRadixBits)) & mask];
  }
  scratch.resize(n);
  for (unsigned d = 0; d < kRadixDigits; ++d) {
    std::array<std::size_t, buckets>& c = count[d];
    // Every item has the same digit: this pass would move nothing.
    if (c[(key(items[0]) >> (d * kRadixBits)) & mask] == n) continue;
    std::size_t start = 0;
    for (std::size_t& b : c) start += std::exchange(b, start);  // counts -> first positions
    for (std::size_t k = 0; k < n; ++k) scratch[c[(key(items[k]) >> (d * kRadixBits)) & mask]++] = items[k];
    std::swap(items, scratch);
  }
}

}  // namespace fcregions
