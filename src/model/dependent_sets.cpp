#include "model/dependent_sets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "base/tolerance.hpp"
#include "geometry/directions.hpp"

namespace fcregions {

namespace {

// The weights of n = 2 or 3 directions into w, or false when they are not
// minimal positively dependent. No allocation: most candidates are not.
// A triple's weight of each force is the sine of its other two, so it
// counts exactly when those two are not parallel within kAngle, decided on
// direction_sine as the pair test decides: a pair of forces is then either a
// dependent pair or inside triples, never both nor neither. The weights
// themselves are taken in the cycle's order, (b, c), (c, a), (a, b); the
// sine in direction_sine's fixed order may differ from them in the last bit,
// which no weight feels but the test at kAngle would.
bool weights_of(const Vec2* f, std::size_t n, double* w) {
  if (n == 2) {
    if (!antiparallel(f[0], f[1])) return false;
    w[0] = w[1] = 0.5;
    return true;
  }
  if (n != 3) return false;
  const double sign = direction_sine(f[1], f[2]) > 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double sine = sign * direction_sine(f[(k + 1) % 3], f[(k + 2) % 3]);
    if (!(sine > 0) || tol::lines_parallel(sine)) return false;
  }
  // cross(b,c) a + cross(c,a) b + cross(a,b) c = 0 for any three vectors.
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    w[k] = sign * accurate_cross(f[(k + 1) % 3], f[(k + 2) % 3]);
    sum += w[k];
  }
  for (std::size_t k = 0; k < 3; ++k) w[k] /= sum;
  return true;
}

// The weights of T_v from the members' cone edges (problem.hpp), whose
// torque is a positive multiple of the one from unit forces: (1, |g_a| / |g_b|)
// for a pair (so (1, 1) when both fingers have the same friction), the
// cross products of the cone edges for a triple.
void cone_weights(const std::vector<Primitive>& prims, const std::size_t* members, std::size_t count, double* w) {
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
int unit_exponent(const Range& coefficients) {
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
constexpr int kPlainScaleExponent = 1022;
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

// T_v from the cone edges, scaled by unit_exponent: a positive multiple of
// the torque from unit forces, exact on axis-parallel dyadic data.
AffineForm cone_torque(const GraspModel& model, const std::size_t* members, std::size_t count) {
  const std::vector<Primitive>& prims = model.primitives;
  double w[3];
  cone_weights(prims, members, count, w);
  AffineForm form{0.0, std::vector<double>(model.finger_count, 0.0)};
  for (std::size_t k = 0; k < count; ++k) {
    const Primitive& p = prims[members[k]];
    form.constant += w[k] * p.cone_tau0;
    form.coef[p.finger] += w[k] * model.orientation;
  }
  const PowerOfTwoScale scale(unit_exponent(form.coef));
  form.constant = scale(form.constant);
  for (double& c : form.coef) c = scale(c);
  return form;
}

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
void set_rows(const GraspModel& model, const std::size_t* members, std::size_t count, const double* weights,
              const double* w, TorqueRow& torque, TorqueRow& cone) {
  const std::vector<Primitive>& prims = model.primitives;
  double term[3], constant = 0.0;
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

// Which side of each other force every force lies on: side(x, y) is the
// sign of f_x x f_y where its plain cross product is farther than
// kSideSlack beyond tol::kAngle from 0, and 0 where it is within
// kAngle - kSideSlack (then direction_sine, within a few ulps of it, is
// within kAngle too: parallel lines). A triple is dependent only when the
// sines of its cycle (b, c), (c, a), (a, b) have one strict sign, each
// beyond kAngle (weights_of): one whose sides are not all one non-zero
// sign cannot be, and is skipped before its weights are computed. The sets
// found are weights_of's exactly; the sides only skip candidates it would
// reject.
// kSideSlack: the plain cross product of two unit vectors is within a few
// ulps of 1 (about 4.4e-16) of the accurate one; 1e-14 covers it 20 times.
constexpr double kSideSlack = 1e-14;

// The numbers of each ordered pair of primitives (x, y) that the triples
// read, at [x * n + y]: the side above, direction_sine and accurate_cross of
// the forces, accurate_cross of the cone edges. Computed once a pair
// instead of once a triple holding it (up to n - 2 of them): the same
// functions of the same two vectors, so the weights below are weights_of's
// and cone_weights' to the bit.
struct PairNumbers {
  struct Pair {
    double sine, cross, cone_cross;
  };

  explicit PairNumbers(const std::vector<Primitive>& prims)
      : n(prims.size()), words((n + 63) / 64), side(n * n, 0), pair(n * n), to(2 * n * words, 0), from(2 * n * words, 0) {
    for (std::size_t x = 0; x < n; ++x)
      for (std::size_t y = 0; y < n; ++y) {
        const Vec2 &f = prims[x].force, &g = prims[y].force;
        const double plain = fcregions::cross(f, g);
        if (std::abs(plain) > tol::kAngle - kSideSlack) side[x * n + y] = plain > 0 ? 1 : -1;
        pair[x * n + y] = {direction_sine(f, g), accurate_cross(f, g),
                           accurate_cross(prims[x].cone_edge, prims[y].cone_edge)};
        if (side[x * n + y] == 0) continue;
        const std::size_t sign = side[x * n + y] > 0 ? 0 : 1;
        to[(sign * n + x) * words + y / 64] |= std::uint64_t{1} << (y % 64);
        from[(sign * n + y) * words + x / 64] |= std::uint64_t{1} << (x % 64);
      }
  }

  // Calls visit(c) for every c > b with side(b, c) == side(c, a) == s, in
  // increasing order: the triples that pass the side screen, read from
  // the bit rows (two words a pair at 128 forces) instead of testing every c.
  template <class Visit>
  void for_each_third(std::size_t a, std::size_t b, std::int8_t s, Visit&& visit) const {
    const std::size_t sign = s > 0 ? 0 : 1;
    const std::uint64_t* out_of_b = &to[(sign * n + b) * words];
    const std::uint64_t* into_a = &from[(sign * n + a) * words];
    for (std::size_t w = (b + 1) / 64; w < words; ++w) {
      std::uint64_t bits = out_of_b[w] & into_a[w];
      if (w == (b + 1) / 64) bits &= ~std::uint64_t{0} << ((b + 1) % 64);
      for (; bits != 0; bits &= bits - 1) visit(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits)));
    }
  }

  // weights_of and cone_weights of the triple whose cycle of pairs (b, c),
  // (c, a), (a, b) is at `cycle`: false when it is not dependent.
  bool triple_weights(const std::size_t cycle[3], double* w, double* cone_w) const {
    const Pair* p[3] = {&pair[cycle[0]], &pair[cycle[1]], &pair[cycle[2]]};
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

  std::size_t n, words;
  std::vector<std::int8_t> side;
  std::vector<Pair> pair;
  // Bit rows of the sides: to[(0 * n + x) * words ...] holds the y with
  // side(x, y) = +1, (1 * n + x) those with -1; from[(. * n + y) ...] the x
  // with side(x, y) = +1 or -1.
  std::vector<std::uint64_t> to, from;
};

// Calls add(members, count, weights, cone_weights) for every minimal
// positively dependent set, in lexicographic order of members (the pair
// {a, b}, then the triples {a, b, c}); the weights are weights_of's, the
// cone weights cone_weights'.
template <class Add>
void for_each_set(const GraspModel& model, Add&& add) {
  const auto& prims = model.primitives;
  const std::size_t n = prims.size();
  const PairNumbers pairs(prims);
  double weights[3], cone_w[3];
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      std::size_t members[3] = {a, b, 0};
      // antiparallel(f_a, f_b), as weights_of tests a pair.
      if (prims[a].force.dot(prims[b].force) < 0 && tol::lines_parallel(pairs.pair[a * n + b].sine)) {
        weights[0] = weights[1] = 0.5;
        cone_weights(prims, members, 2, cone_w);
        add(members, 2, weights, cone_w);
      }
      const std::int8_t ab = pairs.side[a * n + b];
      if (ab == 0) continue;
      pairs.for_each_third(a, b, ab, [&](std::size_t c) {
        const std::size_t cycle[3] = {b * n + c, c * n + a, a * n + b};
        members[2] = c;
        if (pairs.triple_weights(cycle, weights, cone_w)) add(members, 3, weights, cone_w);
      });
    }
}

}  // namespace

std::vector<double> dependence_weights(const std::vector<Vec2>& f) {
  double w[3];
  if (!weights_of(f.data(), f.size(), w)) return {};
  return std::vector<double>(w, w + f.size());
}

std::vector<DependentSet> dependent_sets(const GraspModel& model) {
  const auto& prims = model.primitives;
  std::vector<DependentSet> sets;
  for_each_set(model, [&](const std::size_t* members, std::size_t count, const double* weights, const double*) {
    DependentSet set{std::vector<std::size_t>(members, members + count), std::vector<double>(weights, weights + count),
                     AffineForm{0.0, std::vector<double>(model.finger_count, 0.0)},
                     cone_torque(model, members, count)};
    for (std::size_t k = 0; k < count; ++k) {
      const Primitive& p = prims[members[k]];
      set.torque.constant += weights[k] * p.tau0;
      set.torque.coef[p.finger] += weights[k] * p.kappa;
    }
    sets.push_back(std::move(set));
  });
  return sets;
}

DependentRows dependent_rows(const GraspModel& model) {
  DependentRows rows;
  // Room for about as many sets as the binding instances have (a quarter
  // of the triples: 87 360 of 341 376 at 128 forces), so the rows are not
  // moved as they grow (a fifth of the constructor's time, measured); at
  // most 2^18 sets' room (29 MB) ahead, whatever the hand.
  const std::size_t n = model.primitives.size();
  const std::size_t expected = std::min<std::size_t>(n * n * n / 24 + n, std::size_t{1} << 18);
  rows.members.reserve(expected);
  rows.torque.reserve(expected);
  rows.cone.reserve(expected);
  for_each_set(model, [&](const std::size_t* members, std::size_t count, const double* weights,
                          const double* cone_w) {
    rows.members.emplace_back();
    SetMembers& m = rows.members.back();  // in place (RowSlots says why)
    for (std::size_t k = 0; k < count; ++k) m.index[k] = static_cast<std::uint32_t>(members[k]);
    m.count = static_cast<std::uint32_t>(count);
    rows.torque.emplace_back();
    rows.cone.emplace_back();
    set_rows(model, members, count, weights, cone_w, rows.torque.back(), rows.cone.back());
  });
  return rows;
}

}  // namespace fcregions
