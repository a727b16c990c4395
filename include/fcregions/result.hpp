#pragma once
// What a solver returns: one region per finger, plus what produced it.

//
// Sections: the methods (Method); what produced the regions (MethodDetails,
// per method); the quality of a grasp and of a box (GraspQuality,
// BoxQuality; computed by the library's quality module); the result itself.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "fcregions/geometry.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

// The four ways of finding regions (README "Methods"), by their names on the
// command line and in files.
enum class Method { heuristic, optimize, lp, global };
std::string to_string(Method m);
std::optional<Method> method_from_string(const std::string& name);
inline constexpr Method kAllMethods[] = {Method::heuristic, Method::optimize, Method::lp, Method::global};

// ---------------------------------------------------------------------------
// What produced a result's regions, as each method reports it
// (Result::details): its counters and, for a found result, its construction.
// docs/formats.md "Details of each method" gives every field's meaning; a
// result file holds these fields by the same names (io/result_json.hpp writes and
// reads them). A plain member is always there (a method's counters: in
// every result the method answered); a std::optional one is there in found
// results, or where its comment says. A result read back from a file has
// what the file has (an optional member missing there is absent, never made
// up); a malformed or unknown member is bad input naming it.

// The convex FC-subspace whose box holds the regions ("subspace").
struct SubspaceSummary {
  std::array<std::string, 4> forces;  // f_h, f_k, f_i, f_j as primitive labels, e.g. "0l" (problem.hpp)
  std::array<std::string, 4> ranges;  // "limited" or "infinite", same order
  int sign = 1;                       // 1: sigma > 0, epsilon < 0; -1: the opposite
  int condition = 1;                  // Proposition 3's condition, 1 or 2
  std::string fig5;                   // "a", "b", "c", "d" or "four infinite"
};

// One step-1 choice of Algorithm 2: an arc length on a finger's edge.
struct Step1Choice {
  std::size_t finger = 0;
  double s = 0.0;
};

// Algorithm 2's free points ("choices"), in object coordinates.
struct Algorithm2Choices {
  std::vector<Step1Choice> step1;
  std::optional<Vec2> x;                          // step 2, when the run reached it
  std::optional<std::vector<Vec2>> step4_region;  // step 4, with X: the polygon for X, its vertices in order
  Vec2 y = Vec2(0.0, 0.0);                        // step 5
  std::optional<std::size_t> y_on_edge_of_finger;  // when Y lies on that finger's edge
};

// heuristic: Algorithm 2 with default choices, best over the subspaces.
struct HeuristicDetails {
  std::size_t subspaces = 0;
  std::size_t lps_solved = 0;
  std::optional<SubspaceSummary> subspace;
  std::optional<double> subspace_min_length;
  std::optional<Algorithm2Choices> choices;
  std::optional<std::size_t> alternative;  // which step-1 choice succeeded
  std::optional<bool> from_lp_box;
};

// The SLSQP run of optimize that produced the box ("nlopt").
struct NloptRun {
  std::string algorithm;  // "LD_SLSQP"
  int result = 0;         // nlopt_result
  int evaluations = 0;
  std::size_t start = 0;  // 0: the best choice of the global stage, 1 the second...
};
struct NloptSummary {
  std::optional<NloptRun> local_run;  // nothing: no local run improved on the global stage
};

// optimize: NLopt over Algorithm 2's free points.
struct OptimizeDetails {
  std::size_t subspaces = 0;
  std::size_t subspaces_and_orders = 0;
  std::size_t explored = 0;
  std::size_t local_runs = 0;
  int evaluations = 0;
  std::optional<SubspaceSummary> subspace;
  std::optional<double> subspace_min_length;
  std::optional<Algorithm2Choices> choices;
  std::optional<NloptSummary> nlopt;
  // Growing (grow.hpp) can leave the subspace, so a shorter construction
  // can grow longer than NLopt's: when the heuristic's box, grown, is the
  // longer, the regions are the heuristic's (`subspace`,
  // `subspace_min_length` and `choices` describe its construction, `nlopt`
  // has no local run) and this is the shortest region of NLopt's best
  // construction (lp's optimum; 0 when NLopt found none). Absent otherwise.
  std::optional<double> nlopt_min_length;
};

// GLPK's codes for the LP that gave the regions ("glpk").
struct GlpkCodes {
  int simplex = 0;  // glp_simplex's return code
  int status = 0;   // glp_get_status
};

// lp: the contact-space linear program per subspace and order.
struct LpDetails {
  std::size_t subspaces = 0;
  std::size_t lps_solved = 0;
  std::size_t lp_failures = 0;
  std::optional<std::string> lp_failure;  // why the first failed run failed, when one did
  std::optional<SubspaceSummary> subspace;
  std::optional<double> subspace_min_length;
  // The fingers along each shared edge, by increasing arc length.
  std::optional<std::vector<std::vector<std::size_t>>> order;
  std::optional<GlpkCodes> glpk;
};

// Which corner a bounding set of global bounds: the low one with a
// counter-clockwise pure torque, the high one with a clockwise one.
enum class BoundingRole { ccw, cw };

// A minimal positively dependent force set bounding global's box.
struct BoundingSet {
  BoundingRole role = BoundingRole::ccw;
  std::vector<std::string> forces;  // two labels (a pair) or three (a triple)
  std::vector<double> grasp;        // the corner grasp, one arc length per finger
  double torque = 0.0;              // the set's pure torque at that grasp
  std::optional<std::array<Vec2, 2>> line;  // a pair: its common line, as the two contacts
  std::optional<Vec2> point;                // a triple: where its lines of action meet
};

struct GlobalSearch {
  std::size_t sets = 0;
  std::size_t pairs = 0;
  std::size_t pairs_solved = 0;
  std::size_t simplex_solves = 0;
  std::size_t edge_orders = 0;
};

// global: the exact optimum over the FC-space (found results only).
struct GlobalDetails {
  std::optional<std::vector<BoundingSet>> bounding_sets;  // ccw first, then cw
  std::optional<GlobalSearch> search;
};

// Nothing (std::monostate) when the result was answered before its method
// ran (a finger that cannot reach its edge, forces that cannot span the
// plane), was refused, or was read from a file without its method's details.
using MethodDetails = std::variant<std::monostate, HeuristicDetails, OptimizeDetails, LpDetails, GlobalDetails>;


// ---------------------------------------------------------------------------
// The Ferrari-Canny quality of grasps (docs/quality.md).

// epsilon of one grasp, and a unit u attaining it (in wrench coordinates
// (f_x, f_y, tau / rho)). For a grasp that is not FC, epsilon is 0 and u is a
// direction in which no primitive wrench has a positive component
// (h(u) <= 0, up to the hull-plane tolerance): the grasp cannot resist a
// disturbance along -u.
struct GraspQuality {
  double epsilon = 0.0;
  WrenchDirection direction{};
};

// The worst epsilon over every grasp of the closed box (one interval per
// finger), the corner grasp that attains it (A when the up hemisphere binds,
// else B) and u; 0 when some grasp of the box is not FC.
struct BoxQuality {
  double epsilon = 0.0;
  std::vector<double> grasp;
  WrenchDirection direction{};
  double torque_scale = 1.0;  // the rho it was computed with
};

// ---------------------------------------------------------------------------
// The result.

struct Region {
  std::size_t finger = 0;
  Interval s;  // arc-length interval on the finger's edge
};

// found: regions, certified or not (see Result::certified); none: the
// method answered that it has no regions; refused: the problem is too large
// for the method (pipeline/size_limits.hpp), which did not run.
enum class Status { found, none, refused };
std::string to_string(Status s);
std::optional<Status> status_from_string(const std::string& name);

// The count that made a method refuse a problem, and the method's limit on it
// (pipeline/size_limits.hpp).
struct Refusal {
  std::string count;  // "finger_orders", "subspace_visits", "dependent_sets" or "piece_combinations"
  double value = 0.0;
  double limit = 0.0;
  std::string reason;  // in words, naming the count
};

// With min_quality q > 0, global's regions are a certified lower bound and
// `upper` (proven) the relaxation bound of docs/quality.md section 7.2.
// With distance limits between fingertips (Problem::distances) a method's
// regions come from boxes shrunk to meet them (docs/kinematics.md), so its
// min length is a certified lower bound, bracketed by `upper`:
// - proven (global): no region set under every constraint has a longer min
//   length: the exact optimum with the distance limits dropped;
// - relaxation (lp): the method's own optimum with the distance limits
//   dropped, a bound of its formulation only.
// The gap is upper - min_length; zero when no limit shrank the regions.
struct LengthBounds {
  enum class Kind { proven, relaxation };
  Kind kind = Kind::proven;
  double upper = 0.0;
};
std::string to_string(LengthBounds::Kind k);

// With a min_quality q > 0 (Problem::min_quality): how the regions were
// brought to q (docs/quality.md section 7); every grasp in them has
// quality >= q (box_quality).
// - shrunk: the method's force-closure box, each corner moved towards the
//   box's best grasp until it keeps q (heuristic, lp; and every method
//   with annuli or distance limits): a lower bound on the optimum;
// - improved: then its low corner moved by NLopt under the threshold
//   (optimize, global), or (global) a longer box of the relaxation behind
//   Result::bounds that keeps q: still a lower bound;
// - optimal (global): the min length equals the proven upper bound in
//   Result::bounds, within tol::kConstraint * L.
struct ThresholdRegions {
  enum class Made { shrunk, improved, optimal };
  double min_quality = 0.0;
  Made made = Made::shrunk;
  std::size_t cuts = 0;  // global: the directions of the relaxation behind Result::bounds
  std::size_t nodes = 0;  // global: the nodes of the exact branch and bound (docs/quality.md section 7.4)
};
std::string to_string(ThresholdRegions::Made m);

// How the face driver found a result on faces (docs/theory.md, "Regions on
// faces"): the method on every choice of one edge per finger worth running,
// its best answer grown across the faces' vertices.
struct FaceSearch {
  double edge_combinations = 0;        // choices of one edge per finger
  std::size_t solved = 0;              // of which the method ran on (the rest could not beat the best)
  std::vector<std::size_t> seed_edges;  // found: the edges of the best single-edge answer, per finger
  double seed_min_length = 0.0;        // found: its min length, before growing
  std::size_t piece_combinations = 0;  // found: combinations of pieces the certificate checked
};

struct Result {
  std::string problem;
  std::string method;
  Status status = Status::none;
  std::string reason;              // why `none` or `refused`
  std::optional<Refusal> refusal;  // when `refused`; its reason is `reason`
  std::vector<Region> regions;     // one per finger, in finger order, when found
  double seconds = 0.0;
  bool certified = false;
  // The worst Ferrari-Canny epsilon over the closed regions, with the corner
  // grasp and the direction attaining it (docs/quality.md); found results only.
  std::optional<BoxQuality> quality;
  std::optional<LengthBounds> bounds;  // found results with distance limits, global and lp; global with min_quality > 0
  std::optional<ThresholdRegions> threshold;  // found results with min_quality > 0
  MethodDetails details;  // what produced the regions (above); on faces, the seed's counters only
  // On faces (Problem::has_faces): the regions' `s` are arc lengths of the
  // fingers' faces, and this says how they were found.
  std::optional<FaceSearch> faces;

  double min_length() const;
  // Regions that failed their certificate: a bug. Nothing uncertified is
  // written or counted as found.
  bool failed_certificate() const { return status == Status::found && !certified; }
};

// The box of contact positions that the regions span, in finger order.
std::vector<Interval> box_of(const std::vector<Region>& regions);


}  // namespace fcregions
