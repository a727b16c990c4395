#pragma once
// Which side of each other force every force lies on, as a table and as
// bit rows: the screen that both the enumeration of every dependent set
// (dependent_sets.cpp) and the search for the sets reaching a value
// (set_finder.cpp) pass a triple through before its weights are computed,
// and from which the number of sets is counted without making them.
//
// side(x, y) is the sign of f_x x f_y where its plain cross product is
// farther than kSideSlack beyond tol::kAngle from 0, and 0 where it is
// within kAngle - kSideSlack (then direction_sine, within a few ulps of it,
// is within kAngle too: parallel lines). A triple is dependent only when the
// sines of its cycle (b, c), (c, a), (a, b) have one strict sign, each
// beyond kAngle (triple_weights): one whose sides are not all one non-zero
// sign cannot be, and is skipped before its weights are computed. The sets
// found are triple_weights' exactly; the sides only skip candidates it
// would reject. The plain cross product is exactly antisymmetric (its two
// products are the same numbers either way), so side(y, x) = -side(x, y),
// and the condition on a cycle holds for each rotation and, with the sign
// reversed, for the reversed cycle: it does not depend on which member is
// named first.

#include <cmath>
#include <cstdint>
#include <vector>

#include "base/tolerance.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

// The plain cross product of two unit vectors is within a few ulps of 1
// (about 4.4e-16) of the accurate one; 1e-14 covers it 20 times.
inline constexpr double kSideSlack = 1e-14;

// Whether a plain cross product of two unit vectors is beyond kAngle by
// more than kSideSlack: then their sine is beyond kAngle too, on the same
// side, and no test near kAngle can go the other way.
inline bool beyond_angle(double plain_cross) { return std::abs(plain_cross) > tol::kAngle + kSideSlack; }
inline bool beyond_angle(const Vec2& f, const Vec2& g) { return beyond_angle(fcregions::cross(f, g)); }

// The number of bits set, without a library call (a build for any x86-64
// has no popcnt instruction, and __builtin_popcountll calls libgcc's
// table-driven __popcountdi2: 3 % of a solve at N = 64, perf).
inline std::size_t bit_count(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555u);
  x = (x & 0x3333333333333333u) + ((x >> 2) & 0x3333333333333333u);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fu;
  return static_cast<std::size_t>((x * 0x0101010101010101u) >> 56);
}

// The table's numbers read through plain pointers: a reader's loop keeps
// them in registers (a loop reading through the table itself reloaded them
// after every store of the rows it was writing: 3 % of the enumeration at
// N = 64).
struct SideView {
  std::int8_t at(std::size_t x, std::size_t y) const { return side[x * n + y]; }

  // Calls visit(c) for every c > b with side(b, c) == side(c, a) == s, in
  // increasing order: the triples {a, b, c} that pass the screen (when
  // side(a, b) == s), read from the bit rows (two words a pair at 128
  // forces) instead of testing every c.
  template <class Visit>
  void for_each_third(std::size_t a, std::size_t b, std::int8_t s, Visit&& visit) const {
    for_each_closing(a, b, s, (b + 1) / 64, ~std::uint64_t{0} << ((b + 1) % 64), visit);
  }

  // The same for every c, below a and between a and b too: the cycle
  // (a, b, c) passes the screen, whatever the order of the three indices.
  template <class Visit>
  void for_each_closing(std::size_t a, std::size_t b, std::int8_t s, Visit&& visit) const {
    for_each_closing(a, b, s, 0, ~std::uint64_t{0}, visit);
  }

  // The number of c > b that for_each_third visits, and of every c that
  // for_each_closing visits.
  std::size_t count_thirds(std::size_t a, std::size_t b, std::int8_t s) const {
    return count_closing(a, b, s, (b + 1) / 64, ~std::uint64_t{0} << ((b + 1) % 64));
  }
  std::size_t count_closing(std::size_t a, std::size_t b, std::int8_t s) const {
    return count_closing(a, b, s, 0, ~std::uint64_t{0});
  }

  // Word w of the bit row of the c with side(b, c) == side(c, a) == s.
  std::uint64_t closing_word(std::size_t a, std::size_t b, std::int8_t s, std::size_t w) const {
    return row(to, s, b)[w] & row(from, s, a)[w];
  }

  std::size_t n, words;
  const std::int8_t* side;  // side(x, y) at [x * n + y]
  // Bit rows of the sides: to[(0 * n + x) * words ...] holds the y with
  // side(x, y) = +1, (1 * n + x) those with -1; from[(. * n + y) ...] the x
  // with side(x, y) = +1 or -1.
  const std::uint64_t *to, *from;
  std::size_t marginal;  // ordered pairs with a side whose |plain| is within kSideSlack of kAngle

 private:
  const std::uint64_t* row(const std::uint64_t* bits, std::int8_t s, std::size_t x) const {
    return bits + ((s > 0 ? 0 : 1) * n + x) * words;
  }

  std::size_t count_closing(std::size_t a, std::size_t b, std::int8_t s, std::size_t first_word,
                            std::uint64_t first_mask) const {
    std::size_t count = 0;
    const std::uint64_t* out_of_b = row(to, s, b);
    const std::uint64_t* into_a = row(from, s, a);
    for (std::size_t w = first_word; w < words; ++w) {
      std::uint64_t bits = out_of_b[w] & into_a[w];
      if (w == first_word) bits &= first_mask;
      count += bit_count(bits);
    }
    return count;
  }

  template <class Visit>
  void for_each_closing(std::size_t a, std::size_t b, std::int8_t s, std::size_t first_word, std::uint64_t first_mask,
                        Visit& visit) const {
    const std::uint64_t* out_of_b = row(to, s, b);
    const std::uint64_t* into_a = row(from, s, a);
    for (std::size_t w = first_word; w < words; ++w) {
      std::uint64_t bits = out_of_b[w] & into_a[w];
      if (w == first_word) bits &= first_mask;
      for (; bits != 0; bits &= bits - 1) visit(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
    }
  }
};

class SideTable {
 public:
  explicit SideTable(const std::vector<Primitive>& prims)
      : n_(prims.size()),
        words_((n_ + 63) / 64),
        side_(n_ * n_, 0),
        to_(2 * n_ * words_, 0),
        from_(2 * n_ * words_, 0) {
    for (std::size_t x = 0; x < n_; ++x)
      for (std::size_t y = x + 1; y < n_; ++y) {
        const double plain = fcregions::cross(prims[x].force, prims[y].force);  // -cross(f_y, f_x), exactly
        if (!(std::abs(plain) > tol::kAngle - kSideSlack)) continue;
        // Within kSideSlack of kAngle the sine may fall on either side of
        // it: the triples holding such a pair are decided by their sines.
        if (!beyond_angle(plain)) marginal_ += 2;
        set(x, y, plain > 0 ? 1 : -1);
        set(y, x, plain > 0 ? -1 : 1);
      }
  }

  SideView view() const { return {n_, words_, side_.data(), to_.data(), from_.data(), marginal_}; }

 private:
  void set(std::size_t x, std::size_t y, std::int8_t s) {
    side_[x * n_ + y] = s;
    const std::size_t sign = s > 0 ? 0 : 1;
    to_[(sign * n_ + x) * words_ + y / 64] |= std::uint64_t{1} << (y % 64);
    from_[(sign * n_ + y) * words_ + x / 64] |= std::uint64_t{1} << (x % 64);
  }

  std::size_t n_, words_;
  std::vector<std::int8_t> side_;
  std::vector<std::uint64_t> to_, from_;
  std::size_t marginal_ = 0;
};

}  // namespace fcregions
