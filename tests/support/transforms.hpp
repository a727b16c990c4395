#pragma once
// Problem transformations that must not change any verdict: similarity
// transforms of the plane, and reversing the vertex order (which renumbers
// the edges and flips arc lengths).

#include "fcregions/problem.hpp"

namespace fcregions::test {

struct Similarity {
  double scale = 1.0;
  double angle = 0.0;  // radians, counter-clockwise
  Vec2 shift = Vec2::Zero();
  Vec2 apply(const Vec2& p) const;
};

Problem transformed(const Problem& p, const Similarity& t);
// Arc lengths (and intervals of arc length) scale with the transform.
std::vector<double> transformed(const std::vector<double>& s, const Similarity& t);

// The same problem with its vertices listed in the opposite order. Edge k
// becomes edge n-2-k (mod n), arc length s becomes |edge| - s.
Problem reversed(const Problem& p);

// p with y multiplied by `factor`: every edge within about 1/factor rad of
// vertical unless it was horizontal (a needle). The fingers keep their
// edges, not their limits; min_gap is scaled, torque_scale dropped.
Problem stretched(const Problem& p, double factor);
std::vector<double> reversed_grasp(const Problem& original, const std::vector<double>& s);
std::vector<Interval> reversed_box(const Problem& original, const std::vector<Interval>& box);

}  // namespace fcregions::test

namespace fcregions::test {

// The same polygon with its vertex list rotated by `shift` places: edge k
// becomes edge (k - shift) mod n; arc lengths are unchanged.
Problem relabelled(const Problem& p, std::size_t shift);

// The fingers listed in another order: finger i of the result is finger
// order[i] of `p`.
Problem permuted(const Problem& p, const std::vector<std::size_t>& order);

}  // namespace fcregions::test
