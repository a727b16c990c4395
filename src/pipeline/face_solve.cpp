#include "pipeline/face_solve.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "faces/face_certificate.hpp"
#include "faces/face_problem.hpp"
#include "io/method_details_json.hpp"
#include "methods/method.hpp"
#include "quality/quality.hpp"

namespace fcregions {
namespace {

// A choice of one edge per finger (indices into the faces' edges) and the
// bound on its answer: its shortest allowed interval.
struct Choice {
  std::vector<std::size_t> at;
  double bound = 0.0;
};

std::vector<std::size_t> face_sizes(const std::vector<Face>& faces) {
  std::vector<std::size_t> sizes;
  for (const Face& f : faces) sizes.push_back(f.edges.size());
  return sizes;
}

// Every choice whose edge problem exists and leaves each finger an
// interval, by decreasing bound.
std::vector<Choice> choices(const Problem& problem, const std::vector<Face>& faces) {
  std::vector<Choice> out;
  for_each_combination(face_sizes(faces), [&](const std::vector<std::size_t>& at) {
    const std::optional<Problem> p = edge_problem(problem, faces, at);
    if (!p) return true;
    double bound = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < at.size() && bound > 0; ++i) {
      const std::optional<Interval> a = p->allowed(i);
      bound = a ? std::min(bound, a->length()) : 0.0;
    }
    if (bound > 0) out.push_back({at, bound});
    return true;
  });
  std::stable_sort(out.begin(), out.end(), [](const Choice& a, const Choice& b) { return a.bound > b.bound; });
  return out;
}

// The best certified answer of the method over the choices, skipping those
// whose bound cannot beat it; `first_other` keeps the first answer without
// regions (for the reason when there is no best).
struct SingleEdges {
  std::optional<Result> best;
  std::vector<std::size_t> at;
  std::optional<Result> first_other;
};

SingleEdges best_single_edges(const Problem& problem, const std::vector<Face>& faces, Method method,
                              FaceSearch& search) {
  SingleEdges out;
  for (const Choice& c : choices(problem, faces)) {
    if (out.best && !tol::longer(c.bound, out.best->min_length(), problem.length_scale())) break;
    // Each choice's quality is never read: the grown regions' certificate gives theirs.
    Result r = solve_on_edges(*edge_problem(problem, faces, c.at), method, SolveOptions{false});
    ++search.solved;
    if (r.status == Status::found && r.certified) {
      if (!out.best || tol::longer(r.min_length(), out.best->min_length(), problem.length_scale())) {
        out.best = std::move(r);
        out.at = c.at;
      }
    } else if (!out.first_other) {
      out.first_other = std::move(r);
    }
  }
  return out;
}

// The allowed run of finger i's face that holds its seed region: its reach
// (or the whole face), cut on each edge by its workspace, as the run of
// touching allowed pieces around the seed.
Interval growth_limit(const Problem& problem, const std::vector<Face>& faces, std::vector<std::size_t> at,
                      std::size_t i, Interval seed) {
  const Interval within = problem.fingers[i].reach.value_or(Interval{0.0, faces[i].length});
  if (!problem.fingers[i].workspace) return within;
  std::vector<Interval> pieces;
  for (std::size_t k = 0; k < faces[i].edges.size(); ++k) {
    at[i] = k;
    const std::optional<Problem> p = edge_problem(problem, faces, at);
    if (!p) continue;
    for (const Interval& piece : p->allowed_pieces(i))
      pieces.push_back({piece.lo + faces[i].starts[k], piece.hi + faces[i].starts[k]});
  }
  const double slack = tol::kConstraint * problem.length_scale();
  Interval run = seed;
  for (const Interval& piece : pieces)  // in increasing order: the edges are
    if (piece.lo <= run.hi + slack && piece.hi >= run.lo - slack) run = {std::min(run.lo, piece.lo), std::max(run.hi, piece.hi)};
  for (auto it = pieces.rbegin(); it != pieces.rend(); ++it)  // and the runs before the seed
    if (it->lo <= run.hi + slack && it->hi >= run.lo - slack) run = {std::min(run.lo, it->lo), std::max(run.hi, it->hi)};
  return {std::max(run.lo, within.lo), std::min(run.hi, within.hi)};
}

// The regions with the ends marked in `moving` moved out by d, within
// their limits: end 2i is region i's low end, 2i + 1 its high end.
std::vector<Interval> moved(const std::vector<Interval>& box, const std::vector<Interval>& limit,
                            const std::vector<bool>& moving, double d) {
  std::vector<Interval> out = box;
  for (std::size_t i = 0; i < box.size(); ++i) {
    if (moving[2 * i]) out[i].lo = std::min(box[i].lo, std::max(limit[i].lo, box[i].lo - d));
    if (moving[2 * i + 1]) out[i].hi = std::max(box[i].hi, std::min(limit[i].hi, box[i].hi + d));
  }
  return out;
}

// The ends that can still move: each alone, moved by `step` within its
// limit, keeps the regions accepted.
template <class Accepted>
std::vector<bool> free_ends(const std::vector<Interval>& box, const std::vector<Interval>& limit, double step,
                            Accepted accepted) {
  std::vector<bool> free(2 * box.size(), false);
  for (std::size_t e = 0; e < free.size(); ++e) {
    const Interval& b = box[e / 2];
    const Interval& l = limit[e / 2];
    if (e % 2 == 0 ? b.lo <= l.lo : b.hi >= l.hi) continue;
    std::vector<bool> one(free.size(), false);
    one[e] = true;
    free[e] = accepted(moved(box, limit, one, step));
  }
  return free;
}

// The regions grown across the faces' vertices (docs/theory.md, "Regions
// on faces"): in rounds, every end that can still move is moved out by a
// common distance, the largest the two-corner certificate of every
// combination of pieces accepts (bisection to tol::kFaceGrowth * L: the
// regions grow with it, so every distance below an accepted one is
// accepted); a round ends when one of them is blocked, and the next goes on
// with the others. A heuristic for the max-min: it never shortens a region.
std::vector<Interval> grow_across_vertices(const Problem& problem, FaceCertifier& certifier, std::vector<Interval> box,
                                           const std::vector<Interval>& limit) {
  auto accepted = [&](const std::vector<Interval>& b) {
    return certifier.check(b, FaceCheckLevel::corners).independent;
  };
  const double step = tol::kFaceGrowth * problem.length_scale();
  double reach = 0.0;
  for (const Interval& l : limit) reach = std::max(reach, l.length());
  for (std::size_t round = 0; round < 4 * box.size(); ++round) {
    std::vector<bool> moving = free_ends(box, limit, step, accepted);
    const auto first = std::find(moving.begin(), moving.end(), true);
    if (first == moving.end()) break;
    if (!accepted(moved(box, limit, moving, step))) {  // each alone, not all together: the first alone
      std::fill(moving.begin(), moving.end(), false);
      moving[static_cast<std::size_t>(first - moving.begin())] = true;
    }
    double lo = step, hi = reach;
    if (!accepted(moved(box, limit, moving, hi)))
      while (hi - lo > step) {
        const double mid = 0.5 * (lo + hi);
        (accepted(moved(box, limit, moving, mid)) ? lo : hi) = mid;
      }
    else
      lo = hi;
    box = moved(box, limit, moving, lo);
  }
  return box;
}

// Where the growth starts: the best single-edge regions, and the same
// fingers at a point (a region 2 tol::kFaceGrowth L long) at the first
// vertex of their edges, then at the last: a region centred on a vertex
// can end mid-edge on both sides, which one centred on an edge cannot
// reach by growing both ends alike (on the 256-gon disk 0.5768 against
// 0.5645, tests/test_faces.cpp).
std::vector<std::vector<Interval>> growth_starts(const Problem& problem, const std::vector<Face>& faces,
                                                 const std::vector<std::size_t>& at, const std::vector<Interval>& seed,
                                                 const std::vector<Interval>& limit) {
  std::vector<std::vector<Interval>> starts = {seed};
  const double half = tol::kFaceGrowth * problem.length_scale();
  for (bool last_vertex : {false, true}) {
    std::vector<Interval> start;
    for (std::size_t i = 0; i < seed.size(); ++i) {
      const Face& f = faces[i];
      const double v = last_vertex ? (at[i] + 1 < f.edges.size() ? f.starts[at[i] + 1] : f.length) : f.starts[at[i]];
      const Interval r{std::max(limit[i].lo, v - half), std::min(limit[i].hi, v + half)};
      if (r.lo < r.hi) start.push_back(r);
    }
    if (start.size() == seed.size()) starts.push_back(start);
  }
  return starts;
}

// The longest of the growths from every start that the certificate accepts
// (the seed's first: ties keep it), certified by both certificates; the
// seed itself when no grown box passes the LP certificate too.
std::pair<std::vector<Interval>, FaceCheck> grown_regions(const Problem& problem, const std::vector<Face>& faces,
                                                          const std::vector<std::size_t>& at,
                                                          const std::vector<Interval>& seed,
                                                          const std::vector<Interval>& limit) {
  FaceCertifier certifier(problem, min_quality(problem));
  std::optional<std::pair<std::vector<Interval>, FaceCheck>> best;
  for (const std::vector<Interval>& start : growth_starts(problem, faces, at, seed, limit)) {
    if (!certifier.check(start, FaceCheckLevel::corners).independent) continue;
    std::vector<Interval> box = grow_across_vertices(problem, certifier, start, limit);
    if (best && !tol::longer(min_length(box), min_length(best->first), problem.length_scale())) continue;
    FaceCheck check = certifier.check(box, FaceCheckLevel::full);
    if (check.independent) best.emplace(std::move(box), std::move(check));
  }
  if (best) return std::move(*best);
  return {seed, certifier.check(seed, FaceCheckLevel::full)};
}

Result without_regions(Result result, const SingleEdges& found, const FaceSearch& search) {
  result.faces = search;
  if (!found.first_other) {
    result.reason = "no choice of one edge per finger of the faces leaves every finger an interval to touch";
    return result;
  }
  const Result& other = *found.first_other;
  result.status = other.status == Status::refused ? Status::refused : Status::none;
  result.refusal = other.refusal;
  result.reason = "no choice of one edge per finger of the faces has regions (" + std::to_string(search.solved) +
                  " tried; the first: " + other.reason + ")";
  return result;
}

}  // namespace

Result solve_on_faces(const Problem& problem, Method method) {
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&](Result r) {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  Result result;
  result.problem = problem.name;
  result.method = to_string(method);
  const std::vector<Face> faces = faces_of(problem);
  FaceSearch search;
  search.edge_combinations = combination_count(face_sizes(faces));
  if (search.edge_combinations > kMaxEdgeCombinations) {
    result.status = Status::refused;
    result.reason = "the faces give " + exact_number(search.edge_combinations) +
                    " choices of one edge per finger (edge_combinations), above the limit of " +
                    exact_number(kMaxEdgeCombinations);
    result.refusal = Refusal{"edge_combinations", search.edge_combinations, kMaxEdgeCombinations, result.reason};
    result.faces = search;
    return finish(result);
  }
  SingleEdges found = best_single_edges(problem, faces, method, search);
  if (!found.best) return finish(without_regions(std::move(result), found, search));
  const Result& best = *found.best;
  std::vector<Interval> seed, limit;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const double start_s = faces[i].starts[found.at[i]];
    seed.push_back({start_s + best.regions[i].s.lo, start_s + best.regions[i].s.hi});
    search.seed_edges.push_back(faces[i].edges[found.at[i]]);
  }
  for (std::size_t i = 0; i < faces.size(); ++i) limit.push_back(growth_limit(problem, faces, found.at, i, seed[i]));
  search.seed_min_length = best.min_length();
  const auto [box, check] = grown_regions(problem, faces, found.at, seed, limit);
  result.status = Status::found;
  for (std::size_t i = 0; i < box.size(); ++i) result.regions.push_back({i, box[i]});
  result.certified = check.independent;
  result.quality = check.quality;
  result.threshold = best.threshold;
  if (result.threshold && result.threshold->made == ThresholdRegions::Made::optimal && result.min_length() > best.min_length())
    result.threshold->made = ThresholdRegions::Made::improved;
  result.details = counters_only(best.details);
  search.piece_combinations = check.combinations;
  result.faces = search;
  return finish(result);
}

}  // namespace fcregions
