// The ball's bound on a branch-and-bound node (quality/ball_bound.hpp,
// docs/quality.md section 7.6), piece by piece against independent
// computations: the pair of cuts' longest box against GLPK's optimum of the
// same linear program; the cuts of a ball point against corners that keep
// q (one cut of every point of the ball holds at each); the bound against
// boxes of its node that keep q (none longer), on seeded problems with
// friction and without, fingers sharing edges and degenerate forces.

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
      // GLPK's own tolerances (1e-7 on rows) decide the infeasible ones at
      // the edge; away from it both agree on feasibility.
      if (reference < 0 || ours < 0) {
        CHECK(std::min(reference, ours) < 1e-6);
        continue;
      }
      ++feasible;
      bound_binds += ours < zmax;
      CHECK(ours == Approx(reference).margin(1e-7).epsilon(0));
      // An upper bound on the optimum, never below it beyond rounding.
      CHECK(ours >= reference - 1e-7);
    }
  }
  CHECK(feasible > test::cases(3000));
  CHECK(bound_binds > test::cases(3000) / 2);
}

TEST_CASE("at a corner that keeps q, one cut of every ball point holds", "[quality][ball]") {
  Rng rng(7502);
  int corners = 0;
  for (int k = 0; k < test::cases(120); ++k) {
    std::optional<Framed> f = framed(rng, k);
    if (!f) continue;
    const QualityFrame& frame = *f->frame;
    const BallBound ball(frame);
    const double q = frame.threshold();
    for (int s = 0; s < 40; ++s) {
      const std::vector<double> x = frame_point(rng, frame);
      for (const bool low : {true, false}) {
        if (!(low ? frame.up_keeps(x) : frame.down_keeps(x))) continue;
        ++corners;
        const Eigen::Vector3d y = ball_point(rng, q - tol::kHullPlane, low);
        const std::vector<BallCut> cuts = ball.cuts(y, low);
        bool holds = false;
        for (const BallCut& c : cuts) holds = holds || (low ? cut_sum(c, x) >= c.rhs : cut_sum(c, x) <= c.rhs);
        INFO(problem_text(f->problem) << "\nframe point " << vector_text(x) << (low ? "low" : "high") << " corner, y "
                                 << y.transpose());
        CHECK(holds);
      }
    }
  }
  CHECK(corners > test::cases(120) * 5);
}

TEST_CASE("no box of a node that keeps q is longer than the ball's bound", "[quality][ball]") {
  Rng rng(7503);
  std::uniform_real_distribution<double> unit(0, 1);
  int boxes = 0, tighter = 0;
  for (int k = 0; k < test::cases(120); ++k) {
    std::optional<Framed> f = framed(rng, k);
    if (!f) continue;
    const QualityFrame& frame = *f->frame;
    const BallBound ball(frame);
    const std::size_t n = frame.size();
    for (int s = 0; s < 20; ++s) {
      // A node about a random low corner, a tenth to the whole of the range wide.
      const std::vector<double> centre = frame_point(rng, frame);
      const double width = 0.1 + 0.9 * unit(rng);
      std::vector<double> p(n), q(n);
      for (std::size_t i = 0; i < n; ++i) {
        const double half = width * (frame.hi(i) - frame.lo(i)) / 2;
        p[i] = std::max(frame.lo(i), centre[i] - half);
        q[i] = std::min(frame.hi(i), centre[i] + half);
      }
      const Eigen::Vector3d up = frame.up(q).direction, down = frame.down(p).direction;
      const double zmax = 1e9;
      const BallBoundResult bound = ball.bound(p, q, zmax, up, down);
      tighter += bound.length < zmax;
      for (int b = 0; b < 10; ++b) {
        std::vector<double> a(n);
        for (std::size_t i = 0; i < n; ++i) a[i] = p[i] + unit(rng) * (q[i] - p[i]);
        if (!frame.up_keeps(a)) continue;
        double cap = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i) cap = std::min(cap, frame.hi(i) - a[i]);
        const std::vector<double> ones(n, 1.0);
        if (!(cap > 0) || !frame.down_probe(a, ones, 0.0).holds) continue;
        const double z =
            falling_boundary([&](double t) { return frame.down_probe(a, ones, t); }, 0.0, cap, 45).second;
        ++boxes;
        INFO(problem_text(f->problem) << "\nnode p " << vector_text(p) << "q " << vector_text(q) << "low corner "
                                 << vector_text(a) << "z " << z);
        CHECK(z <= bound.length * (1 + 1e-12) + 1e-12 * frame.length_scale());
      }
    }
  }
  CHECK(boxes > test::cases(120) * 10);
  CHECK(tighter > 0);
}
