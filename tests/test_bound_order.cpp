// The bound order's test without a division (quotient_surely_at_most,
// src/global/bound_order.hpp; docs/theory.md section 8): whenever it says a
// quotient is at most c, the rounded quotient is, on numerators a few ulps
// either side of c den, on every scale from subnormal to near overflow,
// and at the edges (den = 0, c = 0, infinite, NaN, negative); and it says
// so for most numerators below c den by more than a few ulps, so that the
// order reads most sets without dividing.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

#include "global/bound_order.hpp"

using namespace fcregions;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The rule's promise for one (num, den, c): not sure, or the quotient at most c.
bool kept_promise(double num, double den, double c) {
  if (!quotient_surely_at_most(num, den, quotient_skip_factor(c))) return true;
  return !(PairLp::largest_root(num, den) > c) && !(std::min(kInf, PairLp::largest_root(num, den)) > c);
}

}  // namespace

TEST_CASE("a bound told to be at most the cut without dividing is at most the cut", "[global]") {
  std::mt19937_64 rng(3131);
  std::uniform_real_distribution<double> mantissa(0.5, 1.0);
  std::uniform_int_distribution<int> exponent(-1074, 1000), ulps(-12, 12);
  long checked = 0, sure = 0, sure_below = 0, clearly_below = 0;
  for (int k = 0; k < 200000; ++k) {
    const double c = std::ldexp(mantissa(rng), exponent(rng) / 2);
    const double den = k % 7 == 0 ? std::ldexp(mantissa(rng), exponent(rng)) : mantissa(rng) * 2;
    // A numerator near c den: its rounded product moved by a few ulps.
    double num = c * den;
    for (int u = ulps(rng); u != 0; u += u > 0 ? -1 : 1) num = std::nextafter(num, u > 0 ? kInf : -kInf);
    INFO("num " << num << " den " << den << " c " << c);
    CHECK(kept_promise(num, den, c));
    ++checked;
    sure += quotient_surely_at_most(num, den, quotient_skip_factor(c));
    // Clearly below (by a millionth): the rule should say so where the product is normal.
    const double low = c * den * (1 - 1e-6);
    if (std::isnormal(c * den) && std::isnormal(low)) {
      ++clearly_below;
      sure_below += quotient_surely_at_most(low, den, quotient_skip_factor(c));
    }
  }
  INFO("checked " << checked << ", sure " << sure << ", clearly below " << clearly_below << ", sure of those "
                  << sure_below);
  CHECK(sure > checked / 10);               // the few-ulps cases: some are sure
  CHECK(sure_below == clearly_below);       // every clearly lower normal case is
  // The edges: never sure without a normal product or a normal c >= 0.
  const double nan = std::numeric_limits<double>::quiet_NaN(), tiny = std::numeric_limits<double>::denorm_min();
  for (double c : {0.0, -1.0, tiny, nan})
    for (double num : {-kInf, -1.0, -tiny, 0.0, tiny})
      for (double den : {0.0, tiny, 0.5, 1.0}) {
        INFO("num " << num << " den " << den << " c " << c);
        CHECK_FALSE(quotient_surely_at_most(num, den, quotient_skip_factor(c)));
      }
  for (double num : {-1.0, 0.0, 1.0, nan}) {
    CHECK_FALSE(quotient_surely_at_most(num, 0.0, quotient_skip_factor(1.0)));  // den = 0: an infinite root
    CHECK(kept_promise(num, 1.0, kInf));
    CHECK(kept_promise(num, 0.5, std::numeric_limits<double>::max()));
  }
  CHECK(quotient_surely_at_most(1.0, 1.0, quotient_skip_factor(kInf)));  // nothing beats an infinite cut
  CHECK_FALSE(quotient_surely_at_most(nan, 1.0, quotient_skip_factor(1.0)));
}
