#pragma once
// The dependent sets in the order global's loops read them (docs/theory.md
// section 8): by decreasing bound (PairLp::ccw_bound or cw_bound), equal
// bounds in the order of the sets' members, only those whose bound beats a
// floor, made as the loops read on. Two ways to the same sequence:
// BoundOrder reads every set's row (ClosureModel::rows()); OnDemandOrder
// finds them band by band from the top without making the others
// (ClosureModel::each_reaching, docs/theory.md section 12).

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "base/large_array.hpp"
#include "base/radix_sort.hpp"
#include "closure/closure_model.hpp"
#include "global/pair_lp.hpp"
#include "global/set_table.hpp"
#include "model/set_cursor.hpp"

namespace fcregions {

struct Candidate {
  std::size_t set;  // index into the sets the loops' PairLp reads
  double bound;
};

// Whether num / den (den >= 0) is sure to be at most c, rounded or not,
// told without the division from factor = quotient_skip_factor(c): true
// when num < p, p the rounded product of factor and den, and p is normal
// or infinite. With c a normal double >= 0, factor is c (1 - 4u) rounded
// (u the unit roundoff), and each rounding of a normal result gains at
// most a factor 1 + u, so p <= c den (1 - 4u)(1 + u)^2 < c den, and an
// infinite p means c den overflows: either way num < c den exactly, so
// num / den < c, and its rounded quotient is at most c (rounding is
// monotone and c is a double). min(cap, num / den) is then at most c too
// (for finite num and den: -inf / +inf would be a NaN, which min() turns
// into the cap). A negative or subnormal c (factor -inf), a product below
// the normal range (den = 0 among them) and a NaN are never sure. (For c
// within a few ulps of the smallest normal, c (1 - 4u) is subnormal, its
// absolute error below 3u c: the inequality still holds.)
inline double quotient_skip_factor(double c) {
  constexpr double kOneLessFourUlps = 1.0 - 2 * std::numeric_limits<double>::epsilon();  // 1 - 4u, exact
  return c >= std::numeric_limits<double>::min() ? c * kOneLessFourUlps : -std::numeric_limits<double>::infinity();
}
inline bool quotient_surely_at_most(double num, double den, double factor) {
  const double p = factor * den;
  return num < p && p >= std::numeric_limits<double>::min();
}


// The sets whose bound beats `floor`, best first (equal bounds by index),
// made on demand. The loops of search_order stop at the first bound that
// does not beat the incumbent (docs/theory.md section 8), usually after a
// few sets: sorting all D of them (O(D log D), 87 360 at N = 64) was most
// of global_optimum's time, and a heap of all D (make_heap, then a pop a
// read) still a fifth of a solve at N = 64. So the kPopsBeforeSort best of
// both orders are picked in one read of every set's row (`of`: a buffer of
// those that beat the worst of the best so far, cut back to the best when
// full; about one comparison a candidate) and served from a heap of their
// own. The others are not kept: only a loop that reads on past the
// best (with order constraints no dominated set stops the w loop: it can
// read thousands) has them made, by a second read of the rows, and sorted
// (writing every candidate of both orders, 2.8 MB at N = 64, was a tenth
// of a solve there). The rest is sorted by radix (base/radix_sort.hpp;
// std::sort of those 81 440 was 7 % of the solve; the radix sort takes
// about 2 ms where it took 3.5 ms): by set, then stably by bound, which is
// the order of `worse` exactly. `worse` is a strict total order, so every
// correct selection and sort of it gives one sequence: the pops',
// std::sort's and this one (and the buffer keeps what a heap of the best
// kept); and the rest, the candidates worse than the worst kept, are exactly
// those not kept.
class BoundOrder {
  // The best served from a heap before the rest is made and sorted in one
  // go: with chains (no dominated sets, section 8 step 3) the w loop can
  // read thousands of sets, and a pop costs more than its share of a sort.
  static constexpr std::size_t kPopsBeforeSort = 256;

 public:
  // Both orders of `lp`'s `count` sets (which must outlive them).
  static std::pair<BoundOrder, BoundOrder> of(const PairLp& lp, std::size_t count, double floor) {
    std::pair<BoundOrder, BoundOrder> out{BoundOrder(lp, count, true, floor), BoundOrder(lp, count, false, floor)};
    for (std::size_t k = 0; k < count; ++k) {
      const PairLp::BoundTerms t = lp.bound_terms(k);
      if (!out.first.below_cut(t.at_hi, t.slope)) out.first.offer({k, lp.ccw_bound(t)});
      if (!out.second.below_cut(-t.at_lo, t.slope)) out.second.offer({k, lp.cw_bound(t)});
    }
    out.first.serve();
    out.second.serve();
    return out;
  }

  // The k-th best (from 0), nothing past the last: the best popped first,
  // then, once made and sorted, the rest. (`stop` is OnDemandOrder's.)
  std::optional<Candidate> at(std::size_t k, double /*stop*/ = 0) {
    while (popped_.size() <= k && !best_.empty()) {
      std::pop_heap(best_.begin(), best_.end(), worse);
      popped_.push_back(best_.back());
      best_.pop_back();
    }
    if (k < popped_.size()) return popped_[k];
    if (!rest_sorted_) {  // a long read: make the rest and sort it at once
      make_rest();
      sort_rest(floor_);
      rest_sorted_ = true;
    }
    if (k - popped_.size() < rest_.size()) return rest_[k - popped_.size()];
    return std::nullopt;
  }

 private:
  BoundOrder(const PairLp& lp, std::size_t count, bool ccw, double floor)
      : lp_(&lp),
        count_(count),
        ccw_(ccw),
        floor_(floor),
        best_(2 * kPopsBeforeSort),
        cut_{0, floor},
        skip_factor_(quotient_skip_factor(floor)) {}

  // A strict total order: a lower bound, or an equal one and a later set.
  // Function objects, which the heap algorithms inline (a function passed
  // by name is called through its pointer).
  // Without a branch (`|` and `&` of the comparisons): where sets tie
  // within rounding, which of two bounds is larger is a coin's toss.
  struct Worse {
    bool operator()(const Candidate& a, const Candidate& b) const {
      return (a.bound < b.bound) | ((a.bound == b.bound) & (a.set > b.set));
    }
  };
  struct Better {
    bool operator()(const Candidate& a, const Candidate& b) const { return Worse{}(b, a); }
  };
  static constexpr Worse worse{};
  static constexpr Better better{};

  // One set, in index order: kept when it beats the kPopsBeforeSort-th
  // best of those offered before (cut_, once more than that many have
  // been; before, {0, floor}, which a candidate beats exactly when its
  // bound beats the floor), into a buffer that is cut back to the
  // kPopsBeforeSort best whenever it holds twice as many. `worse` is a
  // strict total order, so the best kept at the end are the ones a heap of
  // them (as before) kept: a candidate costs one comparison and a store,
  // kept or not, and a buffer's cut O(kPopsBeforeSort) every
  // kPopsBeforeSort candidates kept. (A heap whose root, the worst kept,
  // each better candidate replaced cost two sift-downs a replacement: where
  // thousands of sets tie within rounding, a quarter of the orders' read,
  // 60 of 400 us on alternate-mu0 at N = 64.)
  void offer(const Candidate& c) {
    best_[kept_] = c;
    kept_ += worse(cut_, c);
    if (kept_ == 2 * kPopsBeforeSort) cut();
  }

  // Whether the bound min(cap, num / den) of a set offered next (den >= 0,
  // the set's slope) is sure not to beat cut_, without the division
  // (quotient_surely_at_most): where thousands of sets tie within rounding
  // (alternate-mu0), most are below the cut and the two divisions a set
  // were a third of the orders' read. A later set with an equal bound is
  // worse, so it is kept exactly when its bound is above cut_'s.
  bool below_cut(double num, double den) const { return quotient_surely_at_most(num, den, skip_factor_); }

  // The buffer back to its kPopsBeforeSort best; cut_ the worst of them.
  void cut() {
    const auto last = best_.begin() + static_cast<std::ptrdiff_t>(kPopsBeforeSort) - 1;
    std::nth_element(best_.begin(), last, best_.begin() + static_cast<std::ptrdiff_t>(kept_), better);
    cut_ = *last;
    skip_factor_ = quotient_skip_factor(cut_.bound);
    kept_ = kPopsBeforeSort;
    has_rest_ = true;
  }

  // After the last offer: best_ becomes a heap of `worse`, for popping.
  void serve() {
    if (kept_ > kPopsBeforeSort) cut();
    best_.resize(kept_);
    if (has_rest_) worst_kept_ = cut_;
    std::make_heap(best_.begin(), best_.end(), worse);
  }

  // The candidates not kept: those beating the floor and worse than the
  // worst kept, in index order.
  void make_rest() {
    if (!has_rest_) return;
    rest_.reserve(count_);
    for (std::size_t k = 0; k < count_; ++k) {
      const Candidate c{k, ccw_ ? lp_->ccw_bound(k) : lp_->cw_bound(k)};
      if (c.bound > floor_ && worse(c, worst_kept_)) rest_.push_back(c);
    }
  }

  // rest_ best first: by ascending set, then stably by descending bound,
  // so that equal bounds keep ascending sets (ties are common: on the star
  // family's symmetric hands runs of equal bounds made std::sort of each
  // run cost more than the whole radix sort). Every bound here beats a
  // floor >= 0 (the incumbent, from kRegion * L up), so it is positive (or
  // +inf), never NaN nor -0, and on positive doubles the order of their bit
  // patterns as unsigned integers is the order of the numbers: equal bounds
  // have equal bits, and ~bits puts the larger first. A negative floor (none
  // today) would allow -0 == +0 with different bits: it takes std::sort.
  void sort_rest(double floor) {
    if (!(floor >= 0)) {
      std::sort(rest_.begin(), rest_.end(), better);
      return;
    }
    LargeArray<Candidate> scratch;
    radix_sort(rest_, scratch, [](const Candidate& c) { return static_cast<std::uint64_t>(c.set); });
    radix_sort(rest_, scratch, [](const Candidate& c) {
      std::uint64_t bits;
      std::memcpy(&bits, &c.bound, sizeof bits);
      return ~bits;
    });
  }

  const PairLp* lp_;
  std::size_t count_;
  bool ccw_;
  double floor_;                   // every candidate's bound beats it
  std::vector<Candidate> best_;    // while offered, the buffer; then a heap of the kPopsBeforeSort best not yet popped
  std::size_t kept_ = 0;           // while offered, the buffer's candidates
  Candidate cut_;                  // what a candidate must beat to be kept (see offer)
  double skip_factor_;             // below_cut's, for cut_
  std::vector<Candidate> popped_;  // the best popped, best first
  bool has_rest_ = false;          // more than kPopsBeforeSort beat the floor
  Candidate worst_kept_{0, 0.0};   // then the worst of the best
  LargeArray<Candidate> rest_;     // the others, once made: best first
  bool rest_sorted_ = false;
};


// The same sequence for the sets of a SetTable, found in bands of bound
// (lower, upper] from the top down: a band is every set whose bound is above
// `lower` (the sets reaching 0, less the critical band for the rounding
// of a bound, at the grasp hi - lower in the frame for ccw, lo + lower for
// cw: docs/theory.md section 12), less those already served, sorted. The
// first band's lower end is just below the largest bound (found by Newton
// steps on the surface's top set); each next one four times as far below
// it, but never below the loops' stop: at(k, stop) is asked with the bound
// the loops stop at (the incumbent and its tie), which only rises, so once
// a band reaches it every set not served has a bound the loops would stop
// at, and none is made. When the largest bound is the length cap, the
// sets whose bound is the cap (all tied: often thousands, of which the
// loops read a few) come first, in the order of their members, from the
// model's cursor as far as the loops read, and the bands below the cap
// after them. `lp` gives the bounds of a row (PairLp::bounds of a
// TorqueRow) and the intervals; its sets are the table's.
class OnDemandOrder {
  static constexpr double kNoBound = std::numeric_limits<double>::infinity();

 public:
  OnDemandOrder(const ClosureModel& closure, const PairLp& lp, SetTable& table, bool ccw, double floor)
      : closure_(&closure), lp_(&lp), table_(&table), ccw_(ccw), floor_(floor) {}

  // Finds the largest bound and the first band below it; false when the
  // surface is not selective for that band (ClosureModel::each_reaching
  // declines: then every set had better be read at once, by a BoundOrder).
  // Before at().
  bool start(double stop);
  std::optional<Candidate> at(std::size_t k, double stop);

 private:
  std::vector<double> grasp(double z) const;
  double bound(const TorqueRow& cone) const;
  double top_bound(double from) const;
  bool next_band(double stop, bool read_all);
  // The next set whose bound is the cap, from the cursor; false past the last.
  bool next_tie();
  double sign() const { return ccw_ ? 1.0 : -1.0; }

  const ClosureModel* closure_;
  const PairLp* lp_;
  SetTable* table_;
  bool ccw_;
  double floor_;                   // every candidate's bound beats it
  bool exhausted_ = false;
  double top_ = 0.0;               // about the largest bound (Newton's)
  double width_ = 0.0;             // how far below top_ the last band reaches
  double upper_ = kNoBound;        // the sets with bounds above it have been served
  std::vector<Candidate> served_;  // best first
  std::optional<SetCursor> ties_;  // while the sets at the cap are served
  // The last band's sets not yet served, best first, each made and added
  // to the table only when served: on the symmetric families the first
  // band holds a thousand sets tied within rounding (1 136 at star-mu0.02,
  // N = 64), of which the walk reads one.
  struct Pending {
    double bound;
    std::uint64_t key;   // set_key: ties by the order of every set's enumeration
    SetMembers members;  // its row is set_row_of them (the model's rows are the same to the bit)
  };
  std::vector<Pending> band_;
  std::size_t band_next_ = 0;
};

}  // namespace fcregions
