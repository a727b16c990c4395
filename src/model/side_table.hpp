#pragma once
// Which side of each other force every force lies on, as bit rows (for
// each force, the forces at +1 and those at -1): the screen that both the enumeration of every dependent set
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

#include <algorithm>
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
  // side(x, y): its bits in the two rows of x.
  std::int8_t at(std::size_t x, std::size_t y) const {
    const std::size_t word = x * words + y / 64, bit = y % 64;
    return static_cast<std::int8_t>(static_cast<int>((to[word] >> bit) & 1) -
                                    static_cast<int>((to[n * words + word] >> bit) & 1));
  }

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

  // The number of c that for_each_closing visits.
  std::size_t count_closing(std::size_t a, std::size_t b, std::int8_t s) const {
    return count_closing(a, b, s, 0, ~std::uint64_t{0});
  }

  // Word w of the bit row of the c with side(b, c) == side(c, a) == s.
  std::uint64_t closing_word(std::size_t a, std::size_t b, std::int8_t s, std::size_t w) const {
    return out_of(b, s)[w] & into(a, s)[w];
  }

  // The bit row of the y with side(x, y) == s (s = +1 or -1).
  const std::uint64_t* out_of(std::size_t x, std::int8_t s) const { return to + ((s > 0 ? 0 : 1) * n + x) * words; }
  // The bit row of the y with side(y, x) == s: side(y, x) = -side(x, y), so
  // the row of the y with side(x, y) == -s.
  const std::uint64_t* into(std::size_t x, std::int8_t s) const { return out_of(x, static_cast<std::int8_t>(-s)); }

  std::size_t n, words;
  // Bit rows of the sides: to[(0 * n + x) * words ...] holds the y with
  // side(x, y) = +1, (1 * n + x) those with -1.
  const std::uint64_t* to;
  std::size_t marginal;  // ordered pairs with a side whose |plain| is within kSideSlack of kAngle

 private:
  std::size_t count_closing(std::size_t a, std::size_t b, std::int8_t s, std::size_t first_word,
                            std::uint64_t first_mask) const {
    std::size_t count = 0;
    const std::uint64_t* out_of_b = out_of(b, s);
    const std::uint64_t* into_a = into(a, s);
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
    const std::uint64_t* out_of_b = out_of(b, s);
    const std::uint64_t* into_a = into(a, s);
    for (std::size_t w = first_word; w < words; ++w) {
      std::uint64_t bits = out_of_b[w] & into_a[w];
      if (w == first_word) bits &= first_mask;
      for (; bits != 0; bits &= bits - 1) visit(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
    }
  }
};

class SideTable {
 public:
  // Each pair's plain cross product once, f_x x f_y for x < y (side(y, x)
  // is its sign reversed: the cross product of (y, x) is its exact
  // negation, the same two products). Row x's bits past x are gathered in
  // registers, those of each later row y at x set there. (The two entries
  // of an int8 table as well and a second set of bit rows by column, every
  // bit read and written back, had cost 2.7 ns a pair, 22 us at 128 forces.)
  explicit SideTable(const std::vector<Primitive>& prims)
      : n_(prims.size()), words_((n_ + 63) / 64), to_(2 * n_ * words_, 0) {
    // Locals throughout: a member counted through `this` was stored back
    // at every pair (the bit rows' stores may alias it).
    std::size_t marginal = 0;
    const std::size_t n = n_, words = words_;
    std::uint64_t* const to = to_.data();
    std::vector<Vec2> forces;
    forces.reserve(n);
    for (const Primitive& p : prims) forces.push_back(p.force);
    for (std::size_t x = 0; x < n; ++x) {
      const Vec2 f = forces[x];
      const std::size_t x_word = x / 64;
      const std::uint64_t x_bit = std::uint64_t{1} << (x % 64);
      for (std::size_t w = x_word; w < words; ++w) {
        std::uint64_t plus = 0, minus = 0;
        for (std::size_t y = std::max(x + 1, w * 64); y < std::min(n, w * 64 + 64); ++y) {
          // Not parallel beyond kAngle - kSideSlack; within kSideSlack of
          // kAngle (marginal) the sine may fall on either side of it: the
          // triples holding such a pair are decided by their sines.
          const double plain = fcregions::cross(f, forces[y]);
          if (!(std::abs(plain) > tol::kAngle - kSideSlack)) continue;
          marginal += beyond_angle(plain) ? 0 : 2;
          const std::uint64_t bit = std::uint64_t{1} << (y % 64);
          if (plain > 0) {
            plus |= bit;
            to[(n + y) * words + x_word] |= x_bit;  // side(y, x) = -1
          } else {
            minus |= bit;
            to[y * words + x_word] |= x_bit;
          }
        }
        to[x * words + w] |= plus;
        to[(n + x) * words + w] |= minus;
      }
    }
    marginal_ = marginal;
  }

  SideView view() const { return {n_, words_, to_.data(), marginal_}; }

 private:
  std::size_t n_, words_;
  std::vector<std::uint64_t> to_;
  std::size_t marginal_ = 0;
};

}  // namespace fcregions
