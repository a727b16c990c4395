#pragma once
// The numbers a minimal dependent set is made of, shared by the enumeration
// of every set (dependent_sets.cpp) and the search for the sets that reach
// a value at one grasp (set_finder.cpp), so that both make each set's
// weights and rows with the same operations in the same order, to the bit:
// the numbers of one ordered pair of forces (PairNumber), a triple's
// weights from the three pairs of its cycle, a set's two flat rows, and
// the table of which side of each force every other force lies on
// (SideTable), which screens triples before their weights are computed.
// Inline: the enumeration's loop keeps a row's slots in registers
// (RowSlots).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "base/tolerance.hpp"
#include "geometry/directions.hpp"
#include "model/dependent_sets.hpp"

namespace fcregions {

// The weights of T_v from the members' cone edges (problem.hpp), whose
// torque is a positive multiple of the one from unit forces: (1, |g_a| / |g_b|)
// for a pair (so (1, 1) when both fingers have the same friction), the
// cross products of the cone edges for a triple.
inline void cone_weights(const std::vector<Primitive>& prims, const std::size_t* members, std::size_t count, double* w) {
  w[0] = w[1] = w[2] = 1.0;
  if (count == 2) {
    w[1] = prims[members[0]].cone_length / prims[members[1]].cone_length;
    return;
  }
  const Vec2 g[3] = {prims[members[0]].cone_edge, prims[members[1]].cone_edge, prims[members[2]].cone_edge};
  for (std::size_t k = 0; k < 3; ++k) w[k] = accurate_cross(g[(k + 1) % 3], g[(k + 2) % 3]);
  const double sign = w[0] > 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 3; ++k) w[k] *= sign;
}

// The power of two (an exponent) that brings the largest |coefficient| into
// [0.5, 1): scaling by it rounds nothing.
template <class Range>
inline int unit_exponent(const Range& coefficients) {
  double largest = 0;
  for (double c : coefficients) largest = std::max(largest, std::abs(c));
  // std::frexp's exponent read from the bits where `largest` is normal
  // (biased exponent 1 to 2046: largest = m 2^e with m in [0.5, 1) for
  // e = biased - 1022); zero, subnormals and the rest take the call.
  std::uint64_t bits;
  std::memcpy(&bits, &largest, sizeof bits);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased >= 1 && biased <= 2046) return biased - 1022;
  int exponent = 0;
  std::frexp(largest, &exponent);
  return exponent;
}

// x * 2^-exponent, exactly std::ldexp(x, -exponent): when 2^-exponent is
// a normal double (|exponent| <= kPlainScaleExponent), the product is the
// exact value rounded once, as ldexp returns it (no rounding at all unless
// it is subnormal); other exponents take ldexp. One multiplication a value
// instead of a libm call: the four ldexp calls a set were 2-3 % of a CLI
// solve at N = 64 under perf.
inline constexpr int kPlainScaleExponent = 1022;
class PowerOfTwoScale {
 public:
  explicit PowerOfTwoScale(int exponent)
      : exponent_(exponent),
        plain_(exponent >= -kPlainScaleExponent && exponent <= kPlainScaleExponent),
        factor_(plain_ ? power_of_two(-exponent) : 0.0) {}
  double operator()(double x) const { return plain_ ? x * factor_ : std::ldexp(x, -exponent_); }

 private:
  // 2^e for a normal e (|e| <= 1022) from its bits: biased exponent e + 1023,
  // mantissa 0 (std::ldexp(1.0, e) exactly, without the libm call).
  static double power_of_two(int e) {
    const std::uint64_t bits = static_cast<std::uint64_t>(e + 1023) << 52;
    double x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }

  int exponent_;
  bool plain_;
  double factor_;
};

// A flat row being built, in named scalars: the compiler keeps them in
// registers, and the row is written to its place once (a row built slot by
// slot where it is stored, at indices known only at run time, had each
// coefficient written and read back; one returned by value and copied,
// 8- and 4-byte stores read back by 16-byte loads, which the store buffer
// cannot forward: each about a third of the sets' time at N = 64, perf).
struct RowSlots {
  double constant = 0.0, c0 = 0.0, c1 = 0.0, c2 = 0.0;
  std::uint32_t f0 = 0, f1 = 0, f2 = 0;

  // Removes the zero coefficients' slots, keeping the others' order (unused
  // slots hold coefficient 0 and finger 0).
  void drop_zero_slots() {
    if (c2 == 0) f2 = 0;
    if (c1 == 0) c1 = c2, f1 = f2, c2 = 0.0, f2 = 0;
    if (c0 == 0) c0 = c1, f0 = f1, c1 = c2, f1 = f2, c2 = 0.0, f2 = 0;
  }

  void write(TorqueRow& row) const {
    row.constant = constant;
    row.coef = {c0, c1, c2};
    row.finger = {f0, f1, f2};
  }
};

// The flat row of sum_k term[k] t[finger of member k] + constant, each
// finger's terms summed in the members' order from 0, as the dense form
// sums them; the members are increasing, so one finger's are consecutive.
// A coefficient that sums to 0 gets no slot (as ClosureModel's rows had).
// Inlined, so that the slots stay in registers (RowSlots).
[[gnu::always_inline]] inline RowSlots flat_row(const std::vector<Primitive>& prims, const std::size_t* members,
                                                std::size_t count, double constant, const double* term) {
  const auto finger = [&](std::size_t k) { return static_cast<std::uint32_t>(prims[members[k]].finger); };
  RowSlots row;
  row.constant = constant;
  row.f0 = finger(0);
  row.c0 = 0.0 + term[0];
  std::size_t slots = 1;
  for (std::size_t k = 1; k < count; ++k) {  // count <= 3: the slots by name
    const std::uint32_t f = finger(k);
    if (slots == 1 && f == row.f0) {
      row.c0 += term[k];
    } else if (slots == 1) {
      row.f1 = f, row.c1 = 0.0 + term[k], slots = 2;
    } else if (slots == 2 && f == row.f1) {
      row.c1 += term[k];
    } else {
      row.f2 = f, row.c2 = 0.0 + term[k], slots = 3;
    }
  }
  row.drop_zero_slots();
  return row;
}

// A set's T_v and its cone form as flat rows, the same numbers as the flat
// forms of DependentSet::torque and cone_torque.
// `w` holds the set's cone weights (cone_weights).
inline void set_rows(const GraspModel& model, const std::size_t* members, std::size_t count, const double* weights,
              const double* w, TorqueRow& torque, TorqueRow& cone) {
  const std::vector<Primitive>& prims = model.primitives;
  double term[3] = {0.0, 0.0, 0.0}, constant = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    constant += weights[k] * prims[members[k]].tau0;
    term[k] = weights[k] * prims[members[k]].kappa;
  }
  flat_row(prims, members, count, constant, term).write(torque);
  constant = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    constant += w[k] * prims[members[k]].cone_tau0;
    term[k] = w[k] * model.orientation;
  }
  RowSlots c = flat_row(prims, members, count, constant, term);
  const PowerOfTwoScale scale(unit_exponent(std::array<double, 3>{c.c0, c.c1, c.c2}));
  c.constant = scale(c.constant);
  c.c0 = scale(c.c0);
  c.c1 = scale(c.c1);
  c.c2 = scale(c.c2);
  c.drop_zero_slots();
  c.write(cone);
}

// The numbers of the ordered pair of primitives (x, y) that a triple
// holding both reads: direction_sine and accurate_cross of the forces,
// accurate_cross of the cone edges.
struct PairNumber {
  double sine, cross, cone_cross;
};

inline PairNumber pair_number(const Primitive& x, const Primitive& y) {
  return {direction_sine(x.force, y.force), accurate_cross(x.force, y.force), accurate_cross(x.cone_edge, y.cone_edge)};
}

// The weights and cone weights of the triple {a, b, c} (ascending) from
// the numbers of its cycle of pairs (b, c), (c, a), (a, b): weights_of and
// cone_weights to the bit (the same functions of the same vectors); false
// when it is not dependent.
inline bool triple_weights(const PairNumber* const p[3], double* w, double* cone_w) {
  const double sign = p[0]->sine > 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double s = sign * p[k]->sine;
    if (!(s > 0) || tol::lines_parallel(s)) return false;
  }
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    w[k] = sign * p[k]->cross;
    sum += w[k];
  }
  for (std::size_t k = 0; k < 3; ++k) w[k] /= sum;
  for (std::size_t k = 0; k < 3; ++k) cone_w[k] = p[k]->cone_cross;
  const double cone_sign = cone_w[0] > 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 3; ++k) cone_w[k] *= cone_sign;
  return true;
}

// Whether primitives a < b are an antiparallel pair (antiparallel(f_a, f_b),
// with the sine the pair's PairNumber holds).
inline bool antiparallel_pair(const Primitive& a, const Primitive& b, double sine) {
  return a.force.dot(b.force) < 0 && tol::lines_parallel(sine);
}

}  // namespace fcregions
