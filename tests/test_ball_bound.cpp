// The ball's bound on a branch-and-bound node (quality/ball_bound.hpp,
// docs/quality.md section 7.6), piece by piece against independent
// computations: the pair of cuts' longest box against GLPK's optimum of the
// same linear program; the cuts of a ball point against corners that keep
// q (one cut of every point of the ball holds at each, on the sphere at
// corners where q binds too); the bound against boxes of its node that keep
// q (none longer) and against the largest of every pair's box; and about
// optima of shipped and bench problems: the optimum itself, or above it by
// a small slope times the node's width where two facets meet. Seeded
// problems with friction and without, fingers sharing edges.

#include <glpk.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "base/tolerance.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/solve.hpp"
#include "quality/ball_bound.hpp"
#include "quality/boundary_search.hpp"
#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using test::Rng;

namespace {

// The linear program of longest_under_cuts, by GLPK: max z over A and z
// with p <= A <= q, 0 <= z <= zmax, A_i + z <= hi_i, the low corner's cut
// on A, the high corner's on A + z. Its optimum, or -1 when infeasible.
double glpk_longest(const BallCut* up, const BallCut* down, const std::vector<double>& p,
                    const std::vector<double>& q, const std::vector<double>& hi, double zmax) {
  const int n = static_cast<int>(p.size());
  std::unique_ptr<glp_prob, decltype(&glp_delete_prob)> lp(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MAX);
  glp_add_cols(lp.get(), n + 1);
  for (int i = 0; i < n; ++i)
    glp_set_col_bnds(lp.get(), i + 1, p[i] < q[i] ? GLP_DB : GLP_FX, p[i], q[i]);
  glp_set_col_bnds(lp.get(), n + 1, GLP_DB, 0.0, zmax);
  glp_set_obj_coef(lp.get(), n + 1, 1.0);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  int row = 0;
  auto add_row = [&](int type, double lo, double up_bound) {
    glp_add_rows(lp.get(), 1);
    ++row;
    glp_set_row_bnds(lp.get(), row, type, lo, up_bound);
  };
  for (int i = 0; i < n; ++i) {
    add_row(GLP_UP, 0.0, hi[i]);
    ia.insert(ia.end(), {row, row});
    ja.insert(ja.end(), {i + 1, n + 1});
    ar.insert(ar.end(), {1.0, 1.0});
  }
  if (up) {
    add_row(GLP_LO, up->rhs, 0.0);
    for (std::size_t k = 0; k < up->terms; ++k)
      ia.push_back(row), ja.push_back(static_cast<int>(up->finger[k]) + 1), ar.push_back(up->coef[k]);
  }
  if (down) {
    add_row(GLP_UP, 0.0, down->rhs);
    double sigma = 0.0;
    for (std::size_t k = 0; k < down->terms; ++k) {
      ia.push_back(row), ja.push_back(static_cast<int>(down->finger[k]) + 1), ar.push_back(down->coef[k]);
      sigma += down->coef[k];
    }
    ia.push_back(row), ja.push_back(n + 1), ar.push_back(sigma);
  }
  glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  const int ret = glp_simplex(lp.get(), &parm);
  if (ret == GLP_ENOPFS || ret == GLP_ENODFS) return -1.0;
  REQUIRE(ret == 0);
  if (glp_get_status(lp.get()) != GLP_OPT) return -1.0;
  return glp_get_obj_val(lp.get());
}

// A random cut on n fingers: one to three of them, coefficients in (0, 2].
BallCut random_cut(Rng& rng, std::size_t n) {
  std::uniform_int_distribution<std::size_t> finger(0, n - 1);
  std::uniform_real_distribution<double> coef(0.01, 2.0);
  BallCut cut;
  const std::size_t terms = 1 + finger(rng) % 3;
  for (std::size_t k = 0; k < terms; ++k) {
    const std::size_t f = finger(rng);
    std::size_t t = 0;
    while (t < cut.terms && cut.finger[t] != f) ++t;
    if (t == cut.terms) cut.finger[cut.terms++] = f;
    cut.coef[t] += coef(rng);
  }
  return cut;
}

std::string vector_text(const std::vector<double>& v) {
  std::ostringstream out;
  out.precision(17);
  for (double x : v) out << x << ' ';
  return out.str();
}

std::string cut_text(const BallCut* c) {
  if (!c) return "none";
  std::ostringstream out;
  out.precision(17);
  for (std::size_t k = 0; k < c->terms; ++k) out << c->coef[k] << "*x" << c->finger[k] << " + ";
  out << "vs " << c->rhs;
  return out.str();
}

// A problem of the sweep with a threshold some grasp reaches, and its frame.
struct Framed {
  Problem problem;
  std::unique_ptr<ClosureModel> closure;
  std::unique_ptr<QualityFrame> frame;
};

std::optional<Framed> framed(Rng& rng, int k) {
  std::optional<Problem> p = test::with_reachable_threshold(test::sweep_problem(rng, k), 0.3 + 0.1 * (k % 5));
  if (!p) return std::nullopt;
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < p->fingers.size(); ++i) allowed.push_back(p->allowed(i).value());
  Framed f{*p, std::make_unique<ClosureModel>(build_grasp_model(*p)), nullptr};
  f.frame = std::make_unique<QualityFrame>(*f.closure, torque_scale(*p), *p->min_quality, allowed);
  return f;
}

// A point of the ball of radius r in the hemisphere `up` (u_tau >= 0) or not.
Eigen::Vector3d ball_point(Rng& rng, double r, bool up) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0, 1);
  Eigen::Vector3d u(normal(rng), normal(rng), normal(rng));
  u.normalize();
  if ((u.z() < 0) == up) u.z() = -u.z();
  return r * std::cbrt(unit(rng)) * u;
}

// A random point of the frame box [lo, hi].
std::vector<double> frame_point(Rng& rng, const QualityFrame& frame) {
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<double> x;
  for (std::size_t i = 0; i < frame.size(); ++i) x.push_back(frame.lo(i) + unit(rng) * (frame.hi(i) - frame.lo(i)));
  return x;
}

double cut_sum(const BallCut& c, const std::vector<double>& x) {
  double s = 0.0;
  for (std::size_t k = 0; k < c.terms; ++k) s += c.coef[k] * x[c.finger[k]];
  return s;
}

}  // namespace

TEST_CASE("the longest box under a pair of cuts is the optimum of its linear program (GLPK)", "[quality][ball]") {
  Rng rng(7501);
  std::uniform_real_distribution<double> unit(0, 1);
  int feasible = 0, bound_binds = 0;
  for (int c = 0; c < test::cases(3000); ++c) {
    const std::size_t n = 2 + c % 5;
    std::vector<double> p(n), q(n), hi(n);
    for (std::size_t i = 0; i < n; ++i) {
      p[i] = unit(rng) * 2 - 1;
      q[i] = p[i] + (c % 7 == 0 ? 0.0 : unit(rng));
      hi[i] = q[i] + unit(rng) * 1.5;
    }
    const double zmax = 0.2 + unit(rng);
    BallCut up = random_cut(rng, n), down = random_cut(rng, n);
    // Right-hand sides about where the cuts bind inside the node.
    std::vector<double> mid(n);
    for (std::size_t i = 0; i < n; ++i) mid[i] = p[i] + unit(rng) * (q[i] - p[i]);
    up.rhs = cut_sum(up, mid) + (unit(rng) - 0.5) * 0.2;
    double sigma = 0.0;
    for (std::size_t k = 0; k < down.terms; ++k) sigma += down.coef[k];
    down.rhs = cut_sum(down, mid) + sigma * unit(rng) * zmax + (unit(rng) - 0.5) * 0.2;
    const BallCut* ups[] = {&up, nullptr, &up};
    const BallCut* downs[] = {&down, &down, nullptr};
    for (int which = 0; which < 3; ++which) {
      INFO("p " << vector_text(p) << "q " << vector_text(q) << "hi " << vector_text(hi) << "zmax " << zmax);
      INFO("up " << cut_text(ups[which]) << "; down " << cut_text(downs[which]));
      const double ours = longest_under_cuts(ups[which], downs[which], p, q, hi, zmax);
      const double reference = glpk_longest(ups[which], downs[which], p, q, hi, zmax);
      // None found where GLPK finds a box is the dangerous answer (the
      // node would be dropped): only a box within GLPK's own tolerance
      // (1e-7 on rows) of infeasible may go. GLPK's infeasible ones at the
      // edge may still be feasible for ours, a bound.
      if (ours < 0) CHECK(reference < 1e-6);
      if (reference < 0 || ours < 0) continue;
      ++feasible;
      bound_binds += ours < zmax;
      CHECK(ours == Approx(reference).margin(1e-7).epsilon(0));
    }
  }
  CHECK(feasible > test::cases(3000));
  CHECK(bound_binds > test::cases(3000) / 2);
}

// Whether one of the cuts holds at x (low: >= its rhs; high: <= it).
bool one_holds(const std::vector<BallCut>& cuts, const std::vector<double>& x, Hemisphere side) {
  for (const BallCut& c : cuts)
    if (side == Hemisphere::up ? cut_sum(c, x) >= c.rhs : cut_sum(c, x) <= c.rhs) return true;
  return false;
}

TEST_CASE("at a corner that keeps q, one cut of every ball point holds", "[quality][ball]") {
  Rng rng(7502);
  int corners = 0, on_q = 0;
  for (int k = 0; k < test::cases(120); ++k) {
    std::optional<Framed> f = framed(rng, k);
    if (!f) continue;
    const QualityFrame& frame = *f->frame;
    const BallBound ball(frame);
    const double q = frame.threshold();
    const std::size_t n = frame.size();
    for (int s = 0; s < 40; ++s) {
      const std::vector<double> x = frame_point(rng, frame);
      for (const Hemisphere side : {Hemisphere::up, Hemisphere::down}) {
        const bool up = side == Hemisphere::up;
        if (!(up ? frame.up_keeps(x) : frame.down_keeps(x))) continue;
        ++corners;
        // A random point of the ball, and the corner moved onto q along the
        // direction that lowers its quality (to the frame's low corner for
        // the low side, the high corner for the high side), with the point
        // of the sphere where the hemisphere's minimum is attained: the
        // tightest case, where the cuts' slack is all there is.
        const Eigen::Vector3d y = ball_point(rng, q, up);
        INFO(problem_text(f->problem) << "\nframe point " << vector_text(x) << (up ? "low" : "high")
                                      << " corner, y " << y.transpose());
        CHECK(one_holds(ball.cuts_of(y, side), x, side));
        std::vector<double> base = x, dir(n);
        for (std::size_t i = 0; i < n; ++i) dir[i] = up ? frame.lo(i) - x[i] : frame.hi(i) - x[i];
        const auto probe = [&](double t) {
          return up ? frame.up_probe(base, dir, t) : frame.down_probe(base, dir, t);
        };
        if (probe(1).holds) continue;  // the whole path keeps q
        const double t = falling_boundary(probe, 0.0, 1.0, 52).second;
        std::vector<double> edge = x;
        for (std::size_t i = 0; i < n; ++i) edge[i] += t * dir[i];
        const Support m = up ? frame.up(edge) : frame.down(edge);
        if (!(m.value < q * (1 + 1e-9))) continue;
        ++on_q;
        const BallCuts cuts = up ? ball.cuts(m.direction, -m.direction) : ball.cuts(-m.direction, m.direction);
        INFO("on q at " << vector_text(edge) << "direction " << m.direction.transpose());
        CHECK(one_holds(up ? cuts.low : cuts.high, edge, side));
      }
    }
  }
  CHECK(corners > test::cases(120) * 5);
  CHECK(on_q > test::cases(120) * 2);
}

TEST_CASE("no box of a node that keeps q is longer than the ball's bound, the best of every pair", "[quality][ball]") {
  Rng rng(7503);
  std::uniform_real_distribution<double> unit(0, 1);
  int boxes = 0, tighter = 0, nodes = 0;
  for (int k = 0; k < test::sample_cases(120); ++k) {
    std::optional<Framed> f = framed(rng, k);
    if (!f) continue;
    const QualityFrame& frame = *f->frame;
    const BallBound ball(frame);
    const std::size_t n = frame.size();
    std::vector<double> hi(n);
    for (std::size_t i = 0; i < n; ++i) hi[i] = frame.hi(i);
    for (int s = 0; s < 20; ++s) {
      // A node about a random low corner, a hundredth to the whole of the
      // range wide, and the ball's points at its corners as the search
      // takes them.
      const std::vector<double> centre = frame_point(rng, frame);
      const double width = std::pow(10.0, -2 * unit(rng));
      std::vector<double> p(n), q(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double half = width * (frame.hi(i) - frame.lo(i)) / 2;
        p[i] = std::max(frame.lo(i), centre[i] - half);
        q[i] = std::min(frame.hi(i), centre[i] + half);
      }
      if (!frame.up_keeps(q)) continue;
      ++nodes;
      double room = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < n; ++i) room = std::min(room, hi[i] - p[i]);
      const double zmax = unit(rng) < 0.5 ? room : room * unit(rng);  // sometimes the node's cap binds
      const BallCuts cuts = ball.cuts(frame.up(q).direction, frame.down(p).direction);
      const BallBoundResult bound = ball.bound(p, q, zmax, cuts);
      tighter += bound.length < zmax;
      INFO(problem_text(f->problem) << "\nnode p " << vector_text(p) << "q " << vector_text(q) << "zmax " << zmax);
      // The bound is the best box of every pair (the order and the early
      // ends of bound() lose none), or zmax when one reaches it: to the
      // last bits, where a pair's search ends a few ulps above the search
      // of one of its cuts alone, which bounds it.
      double every = 0.0;
      for (const BallCut& v : cuts.low)
        for (const BallCut& w : cuts.high) every = std::max(every, longest_under_cuts(&v, &w, p, q, hi, zmax));
      CHECK(bound.length == Approx(every).epsilon(1e-13).margin(1e-15));
      for (int b = 0; b < 10; ++b) {
        std::vector<double> a(n);
        for (std::size_t i = 0; i < n; ++i) a[i] = p[i] + unit(rng) * (q[i] - p[i]);
        if (!frame.up_keeps(a)) continue;
        double cap = zmax;
        for (std::size_t i = 0; i < n; ++i) cap = std::min(cap, frame.hi(i) - a[i]);
        const std::vector<double> ones(n, 1.0);
        if (!(cap > 0) || !frame.down_probe(a, ones, 0.0).holds) continue;
        const double z =
            falling_boundary([&](double t) { return frame.down_probe(a, ones, t); }, 0.0, cap, 45).second;
        ++boxes;
        INFO("low corner " << vector_text(a) << "z " << z);
        CHECK(z <= bound.length * (1 + 1e-12) + 1e-12 * frame.length_scale());
      }
    }
  }
  WARN(nodes << " nodes, the bound below the node's own cap on " << tighter << ", " << boxes << " boxes");
  CHECK(nodes > test::sample_cases(120) * 5);
  CHECK(boxes > test::sample_cases(120) * 10);
  CHECK(tighter > nodes / 8);  // a quarter to a third, measured
}

// The node [A* - w/2, A* + w/2] about the low corner of global's optimal
// box, its bound from the ball's points at that box's corners.
double bound_about(const Framed& f, const std::vector<double>& a, double w, const BallCuts& cuts) {
  const QualityFrame& frame = *f.frame;
  std::vector<double> p = a, q = a;
  for (std::size_t i = 0; i < a.size(); ++i) {
    p[i] = std::max(frame.lo(i), a[i] - w / 2);
    q[i] = std::min(frame.hi(i), a[i] + w / 2);
  }
  return BallBound(frame).bound(p, q, std::numeric_limits<double>::infinity(), cuts).length;
}

// The ball's bound of nodes of widths w about the low corner of global's
// optimal box of `file` at q, relative to the optimum's length, from the
// ball's points at that box's corners.
std::vector<double> excess_about_optimum(const char* file, double q, const std::vector<double>& widths) {
  Problem p = load_problem(test::source_dir() + "/" + file);
  p.min_quality = q;
  const Result r = solve(p, Method::global);
  REQUIRE(r.status == Status::found);
  REQUIRE(r.threshold->made == ThresholdRegions::Made::optimal);
  std::vector<Interval> allowed, box;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) allowed.push_back(p.allowed(i).value());
  for (const Region& g : r.regions) box.push_back(g.s);
  Framed f{p, std::make_unique<ClosureModel>(build_grasp_model(p)), nullptr};
  f.frame = std::make_unique<QualityFrame>(*f.closure, torque_scale(p), q, allowed);
  const QualityFrame& frame = *f.frame;
  const std::vector<double> a = frame.low(box);
  const BallCuts cuts = BallBound(frame).cuts(frame.up(a).direction, frame.down(frame.high(box)).direction);
  std::vector<double> out;
  for (const double w : widths) out.push_back(bound_about(f, a, w, cuts) / r.min_length() - 1);
  return out;
}

TEST_CASE("about an optimum the ball's bound is the optimum, or above it by a small slope where facets meet",
          "[quality][ball]") {
  const std::vector<double> widths{1e-2, 1e-4, 1e-6};
  // One facet binds on each side of the optimal box: the optimum is a
  // vertex of the linear program of the cuts at its touching points, and
  // every node about it within the other cuts' margins has it as bound.
  for (const auto& [file, q] : {std::pair{"problems/global-hexagon-alternate-edges.json", 0.1},
                                std::pair{"problems/square-pinwheel.json", 0.1},
                                std::pair{"problems/fig5c-triangle-friction.json", 0.1},
                                std::pair{"problems/global-triangle-three-friction.json", 0.1},
                                std::pair{"problems/fig5d-wedge-friction.json", 0.1},
                                std::pair{"problems/bench/nearregular-mu0.01-N4.json", 0.05},
                                std::pair{"problems/bench/alternate-mu0.1-N4.json", 0.05}}) {
    CAPTURE(file);
    for (const double e : excess_about_optimum(file, q, widths)) {
      // Never below the optimum: the node holds its box (the regions
      // longer than the min shrunk to it, which keeps q).
      CHECK(e >= -1e-12);
      CHECK(e <= 1e-12);
    }
  }
  // Two facets bind on one side (the low corner on a kink of c_up: its
  // one-sided derivatives differ): one point of the ball sees one of them,
  // and the bound exceeds the optimum by a first-order term, with a slope
  // (6.4e-2 and 1.3e-2 of the length per unit of width, measured) far below
  // the corner bound's (about 0.5 on star-mu0.02-N4).
  for (const auto& [file, q] : {std::pair{"problems/bench/star-mu0.02-N4.json", 0.006},
                                std::pair{"problems/square-friction-mu0.5.json", 0.05}}) {
    CAPTURE(file);
    const std::vector<double> e = excess_about_optimum(file, q, widths);
    for (std::size_t k = 0; k < widths.size(); ++k) {
      CAPTURE(widths[k]);
      CHECK(e[k] >= -1e-12);
      CHECK(e[k] <= 0.1 * widths[k]);
    }
  }
}
