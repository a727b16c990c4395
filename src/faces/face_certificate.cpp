#include "faces/face_certificate.hpp"

#include <cmath>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"
#include "faces/face_problem.hpp"
#include "quality/quality.hpp"

namespace fcregions {
namespace {

// A piece with the index of its edge in the face.
struct IndexedPiece {
  std::size_t k = 0;
  Interval s;
};

std::vector<IndexedPiece> indexed_pieces(const Face& face, const Polygon& polygon, Interval s) {
  std::vector<IndexedPiece> out;
  for (const FacePiece& p : face_pieces(face, polygon, s)) {
    std::size_t k = 0;
    while (face.edges[k] != p.edge) ++k;
    out.push_back({k, p.s});
  }
  return out;
}

// Why a region leaves its face or its reach (with the constraints' slack).
std::optional<std::string> outside_face(const Problem& problem, const std::vector<Face>& faces,
                                        const std::vector<Interval>& box) {
  if (box.size() != problem.fingers.size()) return std::string("not one region per finger");
  const double slack = tol::kConstraint * problem.length_scale();
  for (std::size_t i = 0; i < box.size(); ++i) {
    const Interval limit = problem.fingers[i].reach.value_or(Interval{0.0, faces[i].length});
    const std::string who = "finger " + std::to_string(i) + "'s region [" + exact_number(box[i].lo) + ", " +
                            exact_number(box[i].hi) + "]";
    if (!std::isfinite(box[i].lo) || !std::isfinite(box[i].hi) || box[i].lo > box[i].hi)
      return who + " is not an interval";
    if (box[i].lo < limit.lo - slack || box[i].hi > limit.hi + slack)
      return who + " leaves its face's allowed interval [" + exact_number(limit.lo) + ", " + exact_number(limit.hi) + "]";
  }
  return std::nullopt;
}

std::string in_brackets(const std::string& why) { return why.empty() ? why : " (" + why + ")"; }

// The verdict on one combination: true when it passes, else `out`'s
// failure, reason and (when one is known) grasp; `worst` gets the
// combination's quality when it was computed (full level, or q > 0).
bool check_combination(const Problem& p, const ClosureModel& closure, const std::vector<Interval>& box,
                       FaceCheckLevel level, double q, FaceCheck& out, std::optional<BoxQuality>& worst) {
  auto fail = [&](const char* failure, std::string reason, std::vector<double> grasp) {
    out.failure = failure;
    out.reason = std::move(reason);
    out.grasp = std::move(grasp);
    return false;
  };
  if (std::optional<std::string> why = constraint_violation(p, box)) return fail("outside_constraints", *why, {});
  const ClosureVerdict corners = closure.certify(box);
  if (corners.closure == Closure::not_fc)
    return fail("not_independent", "the two-corner certificate finds a grasp that is not FC" + in_brackets(corners.reason),
                corners.counter_example);
  if (corners.closure == Closure::critical) out.critical = true;
  if (level == FaceCheckLevel::corners && q == 0) return true;
  if (level == FaceCheckLevel::full) {
    const ClosureVerdict lp = certify_box(closure.model(), box);
    if (lp.closure == Closure::not_fc)
      return fail("not_independent", "the LP certificate finds a grasp that is not FC" + in_brackets(lp.reason),
                  lp.counter_example);
  }
  const BoxQuality quality = box_quality(closure, torque_scale(p), box);
  if (!worst || quality.epsilon < worst->epsilon) worst = quality;
  if (q > 0 && !(quality.epsilon >= q)) out.below = quality;
  if (q > 0 && !(quality.epsilon >= q))
    return fail("below_quality", "the grasp has quality " + exact_number(quality.epsilon) + " < " + exact_number(q),
                quality.grasp);
  return true;
}

}  // namespace

FaceCertifier::FaceCertifier(const Problem& problem, double min_quality)
    : problem_(problem), min_quality_(min_quality), faces_(faces_of(problem)) {}

const FaceCertifier::Entry* FaceCertifier::entry(const std::vector<std::size_t>& choice) {
  auto it = entries_.find(choice);
  if (it == entries_.end()) {
    std::optional<Entry> e;
    if (std::optional<Problem> p = edge_problem(problem_, faces_, choice)) {
      ClosureModel closure(build_grasp_model(*p));
      e.emplace(Entry{std::move(*p), std::move(closure)});
    }
    it = entries_.emplace(choice, std::move(e)).first;
  }
  return it->second ? &*it->second : nullptr;
}

FaceCheck FaceCertifier::check(const std::vector<Interval>& box, FaceCheckLevel level) {
  FaceCheck out;
  if (std::optional<std::string> why = outside_face(problem_, faces_, box)) {
    out.failure = "outside_constraints";
    out.reason = *why;
    return out;
  }
  std::vector<std::vector<IndexedPiece>> pieces;
  std::vector<std::size_t> sizes;
  for (std::size_t i = 0; i < box.size(); ++i) {
    pieces.push_back(indexed_pieces(faces_[i], problem_.polygon, box[i]));
    sizes.push_back(pieces.back().size());
  }
  std::optional<BoxQuality> worst;
  std::vector<std::size_t> worst_choice;
  auto visit = [&](const std::vector<std::size_t>& at) {
    ++out.combinations;
    std::vector<std::size_t> choice;
    std::vector<Interval> local;
    for (std::size_t i = 0; i < at.size(); ++i) {
      choice.push_back(pieces[i][at[i]].k);
      local.push_back(pieces[i][at[i]].s);
    }
    const Entry* e = entry(choice);
    std::optional<BoxQuality> quality;
    const bool passes = e && check_combination(e->problem, e->closure, local, level, min_quality_, out, quality);
    if (!e) {
      out.failure = "outside_constraints";
      out.reason = "a piece lies where its finger's reach meets its edge in less than an interval";
    }
    if (quality && (!worst || quality->epsilon < worst->epsilon)) {
      worst = quality;
      worst_choice = choice;
    }
    if (passes) return true;
    for (std::size_t i = 0; i < at.size(); ++i) out.combination.push_back({faces_[i].edges[choice[i]], local[i]});
    last_failed_ = choice;
    return false;
  };
  // The combination that failed last, first: the growth's failing steps
  // then cost one combination, not all those before it.
  if (!last_failed_.empty()) {
    std::vector<std::size_t> at(box.size());
    bool present = true;
    for (std::size_t i = 0; i < box.size() && present; ++i) {
      present = false;
      for (std::size_t j = 0; j < pieces[i].size(); ++j)
        if (pieces[i][j].k == last_failed_[i]) at[i] = j, present = true;
    }
    if (present && !visit(at)) return out;
    if (present) out = FaceCheck{}, worst.reset();  // visited again below
  }
  out.independent = for_each_combination(sizes, visit);
  if (out.independent && worst) {
    for (std::size_t i = 0; i < worst->grasp.size(); ++i) worst->grasp[i] += faces_[i].starts[worst_choice[i]];
    out.quality = worst;
  }
  return out;
}

FaceCheck check_face_regions(const Problem& problem, const std::vector<Interval>& box, FaceCheckLevel level,
                             double min_quality) {
  return FaceCertifier(problem, min_quality).check(box, level);
}

}  // namespace fcregions
