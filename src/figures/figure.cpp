#include "fcregions/figure.hpp"

#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "fcregions/problem.hpp"
#include "figures/figure_paint.hpp"

namespace fcregions {
namespace {

using namespace figure;

// The length of an arrow head, in units; a shorter arrow is not drawn.
constexpr double kArrowHead = 9;

struct Layout {
  double width, height;  // canvas
  double legend_x;       // the legend column starts here
  double margin;         // around the object, room for labels
};

class Figure {
 public:
  Figure(const Problem& problem, const Result& result, cairo_t* cr, const FigureOptions& options)
      : problem_(problem),
        result_(result),
        model_(build_grasp_model(problem)),
        construction_(construction_of(problem, result)),
        fixed_(fixed_ends(problem, result)),
        paint_(cr, std::min(options.width, options.height) / 720.0),
        layout_{double(options.width), double(options.height),
                options.width - std::clamp(0.3 * options.width, 180.0, 340.0), 56 * paint_.u()},
        view_(fit()) {}

  void draw() const {
    cairo_t* cr = paint_.cr();
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_save(cr);
    cairo_rectangle(cr, 0, 0, layout_.legend_x, layout_.height);
    cairo_clip(cr);
    draw_polygon();
    draw_workspaces();
    draw_lines_of_action();
    draw_cones();
    draw_distance_limits();
    draw_regions();
    draw_fixed_ends();
    draw_centre_of_mass();
    draw_worst_grasp();
    draw_concurrency_points();
    draw_scale_bar();
    cairo_restore(cr);
    draw_legend();
  }

 private:
  // Polygon, centre of mass, workspace disks and the construction points
  // near the object.
  View fit() const {
    Vec2 lo = problem_.center_of_mass, hi = lo;
    for (const Vec2& v : problem_.polygon.vertices()) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    const Vec2 centre = (lo + hi) / 2;
    const double reach = 1.5 * (hi - lo).norm();  // farther points stay out of view
    auto include = [&](const Vec2& p) {
      if ((p - centre).norm() <= reach) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    };
    for (const ConcurrencyPoint& c : construction_.points)
      if (c.point) include(*c.point);
    for (const Vec2& p : construction_.step4_region) include(p);
    for (const Finger& f : problem_.fingers)  // workspaces are inputs: always in full
      if (f.workspace) {
        lo = lo.cwiseMin(f.workspace->center - Vec2::Constant(f.workspace->radius));
        hi = hi.cwiseMax(f.workspace->center + Vec2::Constant(f.workspace->radius));
      }
    const double m = layout_.margin;
    return View(lo, hi, m, m, layout_.legend_x - 2 * m, layout_.height - 2 * m - 24 * paint_.u());
  }

  Vec2 at(std::size_t finger, double s) const {
    return view_(problem_.polygon.edge(problem_.fingers[finger].edge).point_at(s));
  }
  Vec2 outward(std::size_t finger) const {
    return -View::direction(problem_.polygon.edge(problem_.fingers[finger].edge).inward);
  }
  double far() const { return 4 * (layout_.width + layout_.height); }

  // The polygon, the step-4 region over its fill, then its outline and
  // edge numbers (just outside each edge's midpoint).
  void draw_polygon() const {
    cairo_t* cr = paint_.cr();
    std::vector<Vec2> pts;
    for (const Vec2& v : problem_.polygon.vertices()) pts.push_back(view_(v));
    paint_.path(pts);
    paint_.colour({0.93, 0.93, 0.93});
    cairo_fill(cr);
    if (construction_.step4_region.size() >= 3) {
      std::vector<Vec2> region;
      for (const Vec2& p : construction_.step4_region) region.push_back(view_(p));
      paint_.path(region);
      paint_.colour(kStep4, 0.55);
      cairo_fill_preserve(cr);
      paint_.colour(kStep4);
      paint_.width(1);
      cairo_stroke(cr);
    }
    paint_.path(pts);
    paint_.colour(kInk);
    paint_.width(1.5);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < problem_.polygon.size(); ++k) {
      const Edge& e = problem_.polygon.edge(k);
      paint_.colour(kMuted);
      paint_.text_beyond("e" + std::to_string(k), view_(e.point_at(e.length / 2)), -View::direction(e.inward), 4, 9);
    }
  }

  // Each finger's workspace, dashed in its colour: the disk's circle, or
  // the annulus's two circles; and its centre, the finger's base.
  void draw_workspaces() const {
    for (std::size_t i = 0; i < problem_.fingers.size(); ++i) {
      const std::optional<Disk>& disk = problem_.fingers[i].workspace;
      if (!disk) continue;
      const Vec2 c = view_(disk->center);
      for (double radius : {disk->radius, disk->inner_radius}) {
        if (radius <= 0) continue;
        cairo_new_path(paint_.cr());
        cairo_arc(paint_.cr(), c.x(), c.y(), radius * view_.scale(), 0, 2 * kPi);
        workspace_pen(finger_colour(i));
        cairo_stroke(paint_.cr());
        paint_.solid();
      }
      base_mark(c, finger_colour(i));
    }
  }

  void workspace_pen(const Rgb& colour) const {
    paint_.colour(colour, 0.8);
    paint_.width(1.2);
    paint_.dash({3, 3});
  }

  // A finger's base: a small filled square.
  void base_mark(const Vec2& at, const Rgb& colour) const {
    const double h = 3.5 * paint_.u();
    paint_.colour(colour);
    cairo_rectangle(paint_.cr(), at.x() - h, at.y() - h, 2 * h, 2 * h);
    cairo_fill(paint_.cr());
  }

  // Where a finger is drawn in a distance limit: its region's midpoint, or
  // its edge's without regions.
  Vec2 finger_middle(std::size_t finger) const {
    for (const Region& r : result_.regions)
      if (r.finger == finger) return at(finger, (r.s.lo + r.s.hi) / 2);
    return at(finger, problem_.polygon.edge(problem_.fingers[finger].edge).length / 2);
  }

  void distance_pen() const {
    paint_.colour(kInk, 0.8);
    paint_.width(1.2);
    paint_.dash({1, 3});
    cairo_set_line_cap(paint_.cr(), CAIRO_LINE_CAP_ROUND);
  }

  // Each distance limit: a dotted line between the two fingers, labelled
  // with its bounds at its middle.
  void draw_distance_limits() const {
    for (const DistanceLimit& limit : problem_.distances) {
      const Vec2 a = finger_middle(limit.i), b = finger_middle(limit.j);
      distance_pen();
      paint_.segment(a, b);
      paint_.solid();
      cairo_set_line_cap(paint_.cr(), CAIRO_LINE_CAP_BUTT);
      std::string label = "d";
      if (limit.min) label = format_number(*limit.min, 4) + " \u2264 " + label;
      if (limit.max) label += " \u2264 " + format_number(*limit.max, 4);
      const Vec2 along = (b - a).norm() > 0 ? (b - a) / (b - a).norm() : Vec2(1, 0);
      const Vec2 side(along.y(), -along.x());  // above a left-to-right line
      paint_.label_beyond(label, (a + b) / 2, side.y() <= 0 ? side : Vec2(-side), 4, 10, kInk);
    }
  }

  // A small filled triangle just outside the edge, pointing at the end.
  void fixed_mark(const Vec2& end, const Vec2& out, const Vec2& along) const {
    const double u = paint_.u();
    const Vec2 tip = end + 2 * u * out, base = end + 10 * u * out;
    paint_.colour(kFixed);
    paint_.path({tip, base + 4 * u * along, base - 4 * u * along});
    cairo_fill(paint_.cr());
  }

  void draw_fixed_ends() const {
    for (const FixedEnd& f : fixed_) {
      const Vec2 out = outward(f.finger), along(-out.y(), out.x());
      fixed_mark(at(f.finger, f.s), out, along);
    }
  }

  void dash_for(const std::string& point) const {
    if (point == "Y")
      paint_.dash({7, 3, 1.5, 3});
    else
      paint_.dash({6, 4});
  }

  void draw_lines_of_action() const {
    for (const ConcurrencyPoint& c : construction_.points) {
      for (const LineOfAction& l : c.lines) {
        const Vec2 p = view_(l.point), d = View::direction(l.direction);
        paint_.colour(kInk, 0.75);
        paint_.width(1);
        dash_for(c.name);
        paint_.segment(p - far() * d, p + far() * d);
        paint_.solid();
        paint_.dot(p, 2.5);
        cairo_fill(paint_.cr());
      }
    }
  }

  // The friction cone (or the normal, without friction) at both ends of every
  // region, drawn inwards the way the finger pushes.
  void draw_cones() const {
    const double length = 46 * paint_.u();
    for (const Region& r : result_.regions) {
      std::vector<Vec2> forces;
      for (const Primitive& p : model_.primitives)
        if (p.finger == r.finger) forces.push_back(View::direction(p.force));
      for (double s : {r.s.lo, r.s.hi}) {
        const Vec2 p = at(r.finger, s);
        const Rgb c = finger_colour(r.finger);
        if (forces.size() == 2) {
          paint_.path({p, p + length * forces[0], p + length * forces[1]});
          paint_.colour(c, 0.16);
          cairo_fill(paint_.cr());
        }
        paint_.colour(c, 0.9);
        paint_.width(1.2);
        for (const Vec2& f : forces) paint_.segment(p, p + length * f);
        if (forces.size() == 1) {  // an arrow head on the normal
          const Vec2 tip = p + length * forces[0], side(-forces[0].y(), forces[0].x());
          paint_.path({tip, tip - 7 * paint_.u() * forces[0] + 3.5 * paint_.u() * side,
                       tip - 7 * paint_.u() * forces[0] - 3.5 * paint_.u() * side});
          cairo_fill(paint_.cr());
        }
      }
    }
  }

  void draw_regions() const {
    cairo_t* cr = paint_.cr();
    if (result_.regions.empty()) {  // no regions: show which edges the fingers are on
      for (std::size_t i = 0; i < problem_.fingers.size(); ++i) {
        const double length = problem_.polygon.edge(problem_.fingers[i].edge).length;
        paint_.colour(finger_colour(i), 0.35);
        paint_.width(4);
        paint_.segment(at(i, 0), at(i, length));
        finger_label(i, at(i, length / 2), 0.5);
      }
      return;
    }
    for (const Region& r : result_.regions) {
      const Vec2 a = at(r.finger, r.s.lo), b = at(r.finger, r.s.hi), out = outward(r.finger);
      const Rgb c = finger_colour(r.finger);
      paint_.colour(c);
      paint_.width(7);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      paint_.segment(a, b);
      paint_.width(1.5);
      for (const Vec2& end : {a, b}) paint_.segment(end - 6 * paint_.u() * out, end + 6 * paint_.u() * out);
      finger_label(r.finger, (a + b) / 2, 1.0);
    }
  }

  void finger_label(std::size_t i, const Vec2& where, double alpha) const {
    paint_.colour(finger_colour(i), alpha);
    paint_.text_beyond("F" + std::to_string(i), where, outward(i), 19, 13, true);
  }

  void draw_centre_of_mass() const {
    const Vec2 c = view_(problem_.center_of_mass);
    const double r = 5 * paint_.u();
    paint_.colour(kInk);
    paint_.width(1.3);
    paint_.dot(c, 5);
    cairo_stroke(paint_.cr());
    paint_.segment(c - Vec2(r * 1.6, 0), c + Vec2(r * 1.6, 0));
    paint_.segment(c - Vec2(0, r * 1.6), c + Vec2(0, r * 1.6));
    paint_.text("CM", c + Vec2(r * 1.4, r * 1.4), 11, false, 0, 0);  // below right: X and Y label above right
  }

  // With a min_quality: the worst-case grasp (Result::quality). Without a
  // threshold the figure stays the paper's Fig. 5 (the result file has the quality).
  const BoxQuality* worst() const {
    return result_.threshold && result_.quality && result_.quality->grasp.size() == result_.regions.size()
               ? &*result_.quality
               : nullptr;
  }

  // A hollow ring in kWorst.
  void worst_mark(const Vec2& at) const {
    paint_.colour({1, 1, 1});
    paint_.dot(at, 5);
    cairo_fill(paint_.cr());
    paint_.colour(kWorst);
    paint_.width(2);
    paint_.dot(at, 5);
    cairo_stroke(paint_.cr());
  }

  // The force part of -u, the disturbance the worst grasp resists least, as
  // an arrow from the centre of mass, 60 units long for a pure force (|u_f| = 1).
  std::optional<Vec2> disturbance() const {
    const BoxQuality* q = worst();
    if (!q) return std::nullopt;
    const Vec2 force = -60 * paint_.u() * View::direction(Vec2(q->direction[0], q->direction[1]));
    if (force.norm() < kArrowHead * paint_.u()) return std::nullopt;  // a torque: no arrow to see
    return force;
  }

  void arrow(const Vec2& from, const Vec2& to) const {
    const Vec2 d = (to - from) / (to - from).norm(), side(-d.y(), d.x());
    const double h = kArrowHead * paint_.u();
    paint_.width(2);
    paint_.segment(from, to - 0.5 * h * d);
    paint_.path({to, to - h * d + 0.45 * h * side, to - h * d - 0.45 * h * side});
    cairo_fill(paint_.cr());
  }

  void draw_worst_grasp() const {
    const BoxQuality* q = worst();
    if (!q) return;
    for (const Region& r : result_.regions) worst_mark(at(r.finger, q->grasp[r.finger]));
    if (const std::optional<Vec2> force = disturbance()) {
      const Vec2 c = view_(problem_.center_of_mass);
      paint_.colour(kWorst);
      arrow(c, c + *force);
      paint_.text_beyond("\u2212u", c + *force, *force / force->norm(), 4, 12, true);
    }
  }

  void draw_concurrency_points() const {
    for (const ConcurrencyPoint& c : construction_.points) {
      if (!c.point) continue;
      const Vec2 p = view_(*c.point);
      paint_.colour({1, 1, 1});
      paint_.dot(p, 5.5);
      cairo_fill(paint_.cr());
      paint_.colour(kInk);
      paint_.dot(p, 4);
      cairo_fill(paint_.cr());
      paint_.text(c.name, p + Vec2(7, -7) * paint_.u(), 14, true, 0, 1);
    }
  }

  void draw_scale_bar() const {
    const double u = paint_.u();
    const double length = round_down_nicely(0.2 * layout_.legend_x / view_.scale());
    const Vec2 a(layout_.margin, layout_.height - 22 * u), b = a + Vec2(length * view_.scale(), 0);
    paint_.colour(kInk);
    paint_.width(2);
    paint_.segment(a, b);
    paint_.width(1);
    for (const Vec2& end : {a, b}) paint_.segment(end - Vec2(0, 4 * u), end + Vec2(0, 4 * u));
    paint_.text(format_number(length, 4), (a + b) / 2 - Vec2(0, 6 * u), 10, false, 0.5, 1);
  }

  // The legend column: what was solved and found, each finger's region,
  // and at the bottom the key to the marks.
  void draw_legend() const {
    cairo_t* cr = paint_.cr();
    paint_.colour({0.975, 0.975, 0.975});
    cairo_rectangle(cr, layout_.legend_x, 0, layout_.width - layout_.legend_x, layout_.height);
    cairo_fill(cr);
    paint_.colour({0.8, 0.8, 0.8});
    paint_.width(1);
    paint_.segment({layout_.legend_x, 0}, {layout_.legend_x, layout_.height});
    const std::vector<KeyEntry> entries = key_entries();
    const double room = std::max(100.0, 16.0 * double(entries.size()) + 4);  // for the key, 16 a line
    const double bottom = layout_.height - room * paint_.u();
    draw_key(entries, std::max(draw_summary(bottom), bottom) + 8 * paint_.u());
  }

  double legend_x() const { return layout_.legend_x + 14 * paint_.u(); }

  // The problem, method, outcome and regions, from the top down to at most
  // `bottom`; returns where they end.
  double draw_summary(double bottom) const {
    const double u = paint_.u(), x = legend_x(), width = layout_.width - x - 10 * u;
    double y = 26 * u;
    auto row = [&](const std::string& s, double size = 12, bool bold = false, const Rgb& c = kInk) {
      paint_.colour(c);
      paint_.text(s, {x, y}, size, bold);
      y += (size + 7) * u;
    };
    for (const std::string& l : wrap(paint_, result_.problem.empty() ? problem_.name : result_.problem, 15, width))
      row(l, 15, true);
    y += 4 * u;
    row("method: " + result_.method);
    if (result_.status == Status::found) {
      row("min length: " + format_number(result_.min_length(), 6));
      row(std::string("certified: ") + (result_.certified ? "yes" : "NO"), 12, !result_.certified);
      if (const std::optional<ThresholdRegions>& t = result_.threshold)
        row("min quality q: " + format_number(t->min_quality, 6) + " (regions " + to_string(t->made) + ")");
      if (const BoxQuality* q = worst()) {
        row("worst \u03b5: " + format_number(q->epsilon, 6));
        // To three decimals, so that a component lost in rounding reads 0 (+ 0.0: not -0).
        auto component = [](double v) { return format_number(std::round(1000 * v) / 1000 + 0.0, 3); };
        row("u = (" + component(q->direction[0]) + ", " + component(q->direction[1]) + ", " +
                component(q->direction[2]) + "), \u03c1 = " + format_number(q->torque_scale, 4),
            11);
      }
      if (const auto* o = std::get_if<OptimizeDetails>(&result_.details); o && o->nlopt_min_length)
        row("the heuristic's box (NLopt's: " + format_number(*o->nlopt_min_length, 6) + ")", 11);
      if (const std::optional<LengthBounds>& b = result_.bounds)  // shrunk to meet distance limits
        row("upper bound: " + format_number(b->upper, 6) + " (" + to_string(b->kind) +
                "), gap " + format_number(b->upper - result_.min_length(), 2),
            11);
    } else {
      row("no regions:", 12, true);
      for (const std::string& l : wrap(paint_, result_.reason, 11, width)) row(l, 11);
    }
    y += 10 * u;
    for (std::size_t i = 0; i < problem_.fingers.size(); ++i) {
      if (y > bottom) {
        row("... and " + std::to_string(problem_.fingers.size() - i) + " more fingers", 11, false, kMuted);
        break;
      }
      paint_.colour(finger_colour(i));
      paint_.width(6);
      paint_.segment({x, y}, {x + 18 * u, y});
      std::string s = "F" + std::to_string(i) + "  edge " + std::to_string(problem_.fingers[i].edge);
      if (i < result_.regions.size())
        s += "  [" + format_number(result_.regions[i].s.lo, 4) + ", " + format_number(result_.regions[i].s.hi, 4) +
             "]";
      paint_.colour(kInk);
      paint_.text(s, {x + 26 * u, y}, 11);
      y += 18 * u;
    }
    return y;
  }

  // One line of the key: what a mark means, and the mark drawn between two
  // points of the line.
  struct KeyEntry {
    std::string text;
    std::function<void(Vec2, Vec2)> mark;
  };

  void draw_key(const std::vector<KeyEntry>& entries, double y) const {
    const double u = paint_.u(), x = legend_x();
    for (const KeyEntry& e : entries) {
      e.mark(Vec2(x, y), Vec2(x + 18 * u, y));
      paint_.colour(kInk);
      paint_.text(e.text, {x + 26 * u, y}, 10);
      y += 16 * u;
    }
  }

  // One entry per kind of mark the figure has.
  std::vector<KeyEntry> key_entries() const {
    cairo_t* cr = paint_.cr();
    const double u = paint_.u();
    std::vector<KeyEntry> entries;
    auto key = [&](const std::string& s, std::function<void(Vec2, Vec2)> mark) {
      entries.push_back({s, std::move(mark)});
    };
    const bool friction = std::any_of(model_.primitives.begin(), model_.primitives.end(),
                                      [](const Primitive& p) { return p.kind != PrimitiveKind::normal; });
    if (!result_.regions.empty())
      key(friction ? "friction cones at region ends" : "normal forces at region ends", [this, u](Vec2 a, Vec2 b) {
        paint_.colour(kMuted);
        paint_.width(1.2);
        paint_.segment(a, b + Vec2(0, -4 * u));
        paint_.segment(a, b + Vec2(0, 4 * u));
      });
    bool points = false;
    for (const ConcurrencyPoint& c : construction_.points) {
      points |= c.point.has_value();
      std::string forces;
      for (const LineOfAction& l : c.lines) forces += (forces.empty() ? "" : ", ") + l.force;
      key(c.name + ": lines of action of " + forces, [this, name = c.name](Vec2 a, Vec2 b) {
        paint_.colour(kInk, 0.75);
        paint_.width(1);
        dash_for(name);
        paint_.segment(a, b);
        paint_.solid();
      });
    }
    if (points) key("X, Y: where they meet", [this, cr](Vec2 a, Vec2 b) {
      paint_.colour(kInk);
      paint_.dot((a + b) / 2, 4);
      cairo_fill(cr);
    });
    bool disks = false, annuli = false;
    for (const Finger& f : problem_.fingers)
      if (f.workspace) (f.workspace->inner_radius > 0 ? annuli : disks) = true;
    if (disks || annuli) {
      key(disks && annuli ? "workspace disks and annuli" : disks ? "workspace disks" : "workspace annuli",
          [this](Vec2 a, Vec2 b) {
            workspace_pen(kMuted);
            paint_.segment(a, b);
            paint_.solid();
          });
      key("finger bases (workspace centres)", [this](Vec2 a, Vec2 b) { base_mark((a + b) / 2, kMuted); });
    }
    if (!problem_.distances.empty()) key("distance limits between fingers", [this](Vec2 a, Vec2 b) {
      distance_pen();
      paint_.segment(a, b);
      paint_.solid();
      cairo_set_line_cap(paint_.cr(), CAIRO_LINE_CAP_BUTT);
    });
    if (!fixed_.empty()) key("region end fixed by a limit", [this, u](Vec2 a, Vec2 b) {
      fixed_mark((a + b) / 2 - Vec2(0, 6 * u), Vec2(0, 1), Vec2(1, 0));
    });
    if (worst()) key("worst-case grasp (\u03b5 = " + format_number(worst()->epsilon, 4) + ")", [this](Vec2 a, Vec2 b) {
      worst_mark((a + b) / 2);
    });
    if (disturbance()) key("\u2212u: the disturbance it resists least", [this](Vec2 a, Vec2 b) {
      paint_.colour(kWorst);
      arrow(a, b);
    });
    if (construction_.step4_region.size() >= 3) key("step-4 region", [this, cr, u](Vec2 a, Vec2 b) {
      paint_.colour(kStep4, 0.6);
      cairo_rectangle(cr, a.x(), a.y() - 5 * u, b.x() - a.x(), 10 * u);
      cairo_fill(cr);
    });
    return entries;
  }

  const Problem& problem_;
  const Result& result_;
  GraspModel model_;
  Construction construction_;
  std::vector<FixedEnd> fixed_;
  Painter paint_;
  Layout layout_;
  View view_;
};

}  // namespace

bool figures_available() { return true; }

void write_figure(const Problem& problem, const Result& result, const std::string& path,
                  const FigureOptions& options) {
  figure::paint_to_file(path, options.width, options.height,
                        [&](cairo_t* cr) { Figure(problem, result, cr, options).draw(); });
}

}  // namespace fcregions
