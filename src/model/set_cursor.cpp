#include "model/set_cursor.hpp"

#include <algorithm>
#include <cmath>

#include "base/fma_clones.hpp"
#include "base/tolerance.hpp"

namespace fcregions {

SetCursor::SetCursor(const GraspModel& model, const SideTable& sides)
    : model_(&model),
      sides_(sides.view()),
      n_(model.primitives.size()),
      into_a_(n_),
      known_(n_, false) {}

FCREGIONS_FMA_CLONES const PairNumber& SetCursor::into_a(std::size_t c) {
  if (!known_[c]) {
    into_a_[c] = pair_number(model_->primitives[c], model_->primitives[a_]);
    known_[c] = true;
  }
  return into_a_[c];
}

// The pair {a, b} itself, when antiparallel: a side beyond kAngle +
// kSideSlack rules it out without its sine (SetFinder::count's rule).
bool SetCursor::pair_set(SetRow& out) {
  const std::vector<Primitive>& prims = model_->primitives;
  const Primitive &pa = prims[a_], &pb = prims[b_];
  const bool clear = sides_.at(a_, b_) != 0 && beyond_angle(pa.force, pb.force);
  if (clear || !antiparallel_pair(pa, pb, ab_.sine)) return false;
  const std::size_t m[2] = {a_, b_};
  double weights[2] = {0.5, 0.5}, cone_w[3];
  cone_weights(prims, m, 2, cone_w);
  out.members.index = {static_cast<std::uint32_t>(a_), static_cast<std::uint32_t>(b_), 0};
  out.members.count = 2;
  set_rows(*model_, m, 2, weights, cone_w, out.torque, out.cone);
  return true;
}

// The pair numbers (three accurate_cross each) in FMA copies (base/fma_clones.hpp).
FCREGIONS_FMA_CLONES bool SetCursor::triple_set(std::size_t c, SetRow& out) {
  const std::vector<Primitive>& prims = model_->primitives;
  const PairNumber bc = pair_number(prims[b_], prims[c]);
  const PairNumber* const p[3] = {&bc, &into_a(c), &ab_};
  double weights[3], cone_w[3];
  if (!triple_weights(p, weights, cone_w)) return false;
  const std::size_t m[3] = {a_, b_, c};
  out.members.index = {static_cast<std::uint32_t>(a_), static_cast<std::uint32_t>(b_), static_cast<std::uint32_t>(c)};
  out.members.count = 3;
  set_rows(*model_, m, 3, weights, cone_w, out.torque, out.cone);
  return true;
}

FCREGIONS_FMA_CLONES void SetCursor::start_triples() {
  ab_ = pair_number(model_->primitives[a_], model_->primitives[b_]);
  side_ = sides_.at(a_, b_);
  w_ = (b_ + 1) / 64;
  bits_ = 0;
  if (side_ != 0 && w_ < sides_.words)
    bits_ = sides_.closing_word(a_, b_, side_, w_) & (~std::uint64_t{0} << ((b_ + 1) % 64));
}

// for_each_set's loops (dependent_sets.cpp), one set at a time: for each
// pair a < b its own set, then its triples {a, b, c}, c > b increasing.
std::optional<SetRow> SetCursor::next() {
  SetRow out;
  while (a_ < n_) {
    if (b_ >= n_) {
      ++a_;
      b_ = a_ + 1;
      pair_tried_ = false;
      std::fill(known_.begin(), known_.end(), false);
      continue;
    }
    if (!pair_tried_) {
      pair_tried_ = true;
      start_triples();
      if (pair_set(out)) {
        ++made_;
        return out;
      }
    }
    while (side_ != 0) {
      if (bits_ == 0) {
        if (++w_ >= sides_.words) break;
        bits_ = sides_.closing_word(a_, b_, side_, w_);
        continue;
      }
      const std::size_t c = w_ * 64 + static_cast<std::size_t>(__builtin_ctzll(bits_));
      bits_ &= bits_ - 1;
      if (triple_set(c, out)) {
        ++made_;
        return out;
      }
    }
    ++b_;
    pair_tried_ = false;
  }
  return std::nullopt;
}

}  // namespace fcregions
