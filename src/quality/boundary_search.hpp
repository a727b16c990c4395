#pragma once
// Where a monotone predicate on one parameter changes, found by bisection
// that also takes what each failing probe knows: the threshold searches'
// one-dimensional steps (docs/quality.md section 7.5). Internal.
//
// A probe at x says whether the predicate holds there, and when not, a
// `cut` (a point from x towards where it holds, short of which it fails
// everywhere: x itself when the probe knows no more) and a `guess` (where
// the probe expects it to start holding; NaN for none). The quality's
// cuts and guesses come from the plane that misses q (QualityFrame's
// up_probe and down_probe): a cut is exact wherever that plane keeps its
// normal, a guess wherever it keeps its three wrenches.

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace fcregions {

struct Probe {
  bool holds = false;
  double cut = 0.0;
  double guess = std::numeric_limits<double>::quiet_NaN();
};

// The boundary b of a predicate that fails on [lo, b) and holds on
// [b, hi] (at hi without a probe), to 2^-steps of hi - lo, in at most
// 2 * steps probes: bisection, except that a failing probe's guess is
// probed next when it lies beyond it, and a guess that holds is followed
// by the point just short of it (which, failing, closes the bracket); a
// cut is probed too, and the cut of a probe at a cut only when it took a
// quarter of what was left (a chain of smaller ones would creep). Returns
// {sure, holding}: nothing in [lo, sure) holds, `holding` does (hi when
// no probe held).
template <class ProbeAt>
std::pair<double, double> rising_boundary(ProbeAt probe, double lo, double hi, int steps) {
  const double resolution = std::ldexp(hi - lo, -steps);
  // The point resolution / 2 from x towards y, or the next double when
  // that is too close to tell from x.
  auto near = [&](double x, double y) {
    const double step = x < y ? x + resolution / 2 : x - resolution / 2;
    return step != x ? step : std::nextafter(x, y);
  };
  double next = lo;
  bool guessed = false, at_cut = false;  // whether `next` is a guess, a cut
  for (int probes = 0; probes < 2 * steps && hi - lo > resolution; ++probes) {
    const Probe p = probe(next);
    const double before = hi - next;
    if (p.holds) {
      hi = next;
      if (!(next > lo)) lo = next;  // nothing short of it holds: the boundary itself
    } else {
      lo = std::max(lo, std::min(std::max(p.cut, next), hi));
    }
    const double mid = lo + (hi - lo) / 2;
    if (!(mid > lo && mid < hi)) break;  // adjacent doubles
    const bool was_guess = guessed, was_cut = at_cut;
    guessed = at_cut = false;
    if (!p.holds && p.guess > next && p.guess >= lo && p.guess < hi) {
      next = p.guess;
      guessed = true;
    } else if (p.holds && was_guess && near(hi, lo) > lo) {
      next = near(hi, lo);  // just short of a guess that holds
    } else if (!p.holds && was_guess && near(lo, hi) < hi) {
      next = near(lo, hi);  // just past a guess that missed by its rounding
    } else if (!p.holds && lo > next && (!was_cut || lo - next >= before / 4)) {
      next = lo;
      at_cut = true;
    } else {
      next = mid;
    }
  }
  return {lo, hi};
}

// The same for a predicate that holds on [lo, b] and fails on (b, hi]
// (at lo without a probe), its cuts and guesses pointing down: {sure,
// holding} with nothing in (sure, hi] holding.
template <class ProbeAt>
std::pair<double, double> falling_boundary(ProbeAt probe, double lo, double hi, int steps) {
  const auto [sure, holding] = rising_boundary(
      [&](double y) {
        const Probe p = probe(-y);
        return Probe{p.holds, -p.cut, -p.guess};
      },
      -hi, -lo, steps);
  return {-sure, -holding};
}

}  // namespace fcregions
