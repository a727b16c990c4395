#include "figures/figure_legend.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "base/number_text.hpp"
#include "figures/figure_construction.hpp"
#include "figures/figure_hand.hpp"
#include "figures/figure_limits.hpp"
#include "figures/figure_quality.hpp"
#include "model/face.hpp"

namespace fcregions::figure {

namespace {

// Where the legend's text and marks start.
double legend_left(const Scene& scene) { return scene.layout().legend_x + 14 * scene.paint().u(); }

// The problem, method, outcome and regions, from the top down to at most
// `bottom`; returns where they end.
double draw_summary(const Scene& scene, double bottom) {
  const Painter& paint = scene.paint();
  const Problem& problem = scene.problem();
  const Result& result = scene.result();
  const double u = paint.u(), x = legend_left(scene), width = scene.layout().width - x - 10 * u;
  double y = 26 * u;
  auto row = [&](const std::string& s, double size = 12, bool bold = false, const Rgb& c = kInk) {
    paint.colour(c);
    paint.text(s, {x, y}, size, bold);
    y += (size + 7) * u;
  };
  for (const std::string& l : wrap(paint, result.problem.empty() ? problem.name : result.problem, 15, width))
    row(l, 15, true);
  y += 4 * u;
  row("method: " + result.method);
  if (result.status == Status::found) {
    row("min length: " + format_number(result.min_length(), 6));
    row(std::string("certified: ") + (result.certified ? "yes" : "NO"), 12, !result.certified);
    if (const std::optional<ThresholdRegions>& t = result.threshold)
      row("min quality q: " + format_number(t->min_quality, 6) + " (regions " + to_string(t->made) + ")");
    if (const BoxQuality* q = worst(result)) {
      row("worst \u03b5: " + format_number(q->epsilon, 6));
      // To three decimals, so that a component lost in rounding reads 0 (+ 0.0: not -0).
      auto component = [](double v) { return format_number(std::round(1000 * v) / 1000 + 0.0, 3); };
      row("u = (" + component(q->direction[0]) + ", " + component(q->direction[1]) + ", " +
              component(q->direction[2]) + "), \u03c1 = " + format_number(q->torque_scale, 4),
          11);
    }
    if (const auto* o = std::get_if<OptimizeDetails>(&result.details); o && o->nlopt_min_length)
      row("the heuristic's box (NLopt's: " + format_number(*o->nlopt_min_length, 6) + ")", 11);
    if (const std::optional<LengthBounds>& b = result.bounds)  // shrunk to meet distance limits
      row("upper bound: " + format_number(b->upper, 6) + " (" + to_string(b->kind) + "), gap " +
              format_number(b->upper - result.min_length(), 2),
          11);
  } else {
    row("no regions:", 12, true);
    for (const std::string& l : wrap(paint, result.reason, 11, width)) row(l, 11);
  }
  y += 10 * u;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    if (y > bottom) {
      row("... and " + std::to_string(problem.fingers.size() - i) + " more fingers", 11, false, kMuted);
      break;
    }
    paint.colour(finger_colour(i));
    paint.width(6);
    paint.segment({x, y}, {x + 18 * u, y});
    const Finger& f = problem.fingers[i];
    std::string s = "F" + std::to_string(i) + (on_face(f) ? "  face [" + std::to_string(f.edge) + ", " +
                                                                 std::to_string(*f.face_last) + "]"
                                                           : "  edge " + std::to_string(f.edge));
    if (i < result.regions.size())
      s += "  [" + format_number(result.regions[i].s.lo, 4) + ", " + format_number(result.regions[i].s.hi, 4) + "]";
    paint.colour(kInk);
    paint.text(s, {x + 26 * u, y}, 11);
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

void draw_key(const Scene& scene, const std::vector<KeyEntry>& entries, double y) {
  const double u = scene.paint().u(), x = legend_left(scene);
  for (const KeyEntry& e : entries) {
    e.mark(Vec2(x, y), Vec2(x + 18 * u, y));
    scene.paint().colour(kInk);
    scene.paint().text(e.text, {x + 26 * u, y}, 10);
    y += 16 * u;
  }
}

using Key = std::function<void(const std::string&, std::function<void(Vec2, Vec2)>)>;

// The workspaces' lines of the key: their circles where the canvas shows
// some, the mark where they leave it, the circles it does not show, and the
// bases it shows.
void workspace_entries(const Scene& scene, const Key& key) {
  const Painter& paint = scene.paint();
  bool disks = false, annuli = false, leaves = false, bases = false;
  std::string beyond;
  for (std::size_t i = 0; i < scene.problem().fingers.size(); ++i) {
    const std::optional<Disk>& w = scene.problem().fingers[i].workspace;
    if (!w) continue;
    const Vec2 c = scene.view()(w->center);
    bases |= scene.visible(c);
    bool shown = false, gone = false;
    for (double radius : {w->radius, w->inner_radius}) {
      if (radius <= 0) continue;
      const InFrame in = circle_in_frame(scene, c, radius * scene.view().scale());
      shown |= in != InFrame::beyond;
      leaves |= in == InFrame::leaves;
      gone |= in == InFrame::beyond;
    }
    if (shown) (w->inner_radius > 0 ? annuli : disks) = true;
    if (gone) beyond += (beyond.empty() ? "F" : ", F") + std::to_string(i);
  }
  auto dashed = [&paint](Vec2 a, Vec2 b) {
    workspace_pen(paint, kMuted);
    paint.segment(a, b);
    paint.solid();
  };
  if (disks || annuli)
    key(disks && annuli ? "workspace disks and annuli" : disks ? "workspace disks" : "workspace annuli", dashed);
  if (leaves)
    key("where a workspace circle leaves the frame",
        [&paint](Vec2 a, Vec2 b) { leaves_mark(paint, (a + b) / 2, Vec2(1, 0), kMuted); });
  if (!beyond.empty()) key("workspace circles beyond the frame: " + beyond, [](Vec2, Vec2) {});
  if (bases) key("finger bases (workspace centres)", [&paint](Vec2 a, Vec2 b) { base_mark(paint, (a + b) / 2, kMuted); });
}

// One entry per kind of mark the figure has.
std::vector<KeyEntry> key_entries(const Scene& scene) {
  const Painter& paint = scene.paint();
  cairo_t* cr = paint.cr();
  const double u = paint.u();
  std::vector<KeyEntry> entries;
  auto key = [&](const std::string& s, std::function<void(Vec2, Vec2)> mark) {
    entries.push_back({s, std::move(mark)});
  };
  const std::vector<Primitive>& primitives = scene.model().primitives;
  const bool friction = std::any_of(primitives.begin(), primitives.end(),
                                    [](const Primitive& p) { return p.kind != PrimitiveKind::normal; });
  if (!scene.result().regions.empty())
    key(friction ? "friction cones at region ends" : "normal forces at region ends", [&paint, u](Vec2 a, Vec2 b) {
      paint.colour(kMuted);
      paint.width(1.2);
      paint.segment(a, b + Vec2(0, -4 * u));
      paint.segment(a, b + Vec2(0, 4 * u));
    });
  std::string shown;  // the concurrency points on the visible canvas
  for (const ConcurrencyPoint& c : scene.construction().points) {
    if (c.point && scene.visible(scene.view()(*c.point))) shown += (shown.empty() ? "" : ", ") + c.name;
    std::string forces;
    for (const LineOfAction& l : c.lines) forces += (forces.empty() ? "" : ", ") + l.force;
    key(c.name + ": lines of action of " + forces, [&paint, name = c.name](Vec2 a, Vec2 b) {
      line_of_action_pen(paint, name);
      paint.segment(a, b);
      paint.solid();
    });
  }
  if (!shown.empty()) key(shown + ": where they meet", [&paint, cr](Vec2 a, Vec2 b) {
    paint.colour(kInk);
    paint.dot((a + b) / 2, 4);
    cairo_fill(cr);
  });
  workspace_entries(scene, key);
  if (!scene.chains().empty())
    key("hand links: base, elbow, tip", [&paint](Vec2 a, Vec2 b) {
      link_pen(paint, 7);  // the palette's grey
      paint.segment(a, b);
    });
  if (!scene.problem().distances.empty())
    key("distance limits between fingers", [&paint](Vec2 a, Vec2 b) { distance_line(paint, a, b); });
  if (!scene.fixed().empty()) key("region end fixed by a limit", [&paint, u](Vec2 a, Vec2 b) {
    fixed_mark(paint, (a + b) / 2 - Vec2(0, 6 * u), Vec2(0, 1), Vec2(1, 0));
  });
  if (const BoxQuality* q = worst(scene.result()))
    key("worst-case grasp (\u03b5 = " + format_number(q->epsilon, 4) + ")",
        [&paint](Vec2 a, Vec2 b) { worst_mark(paint, (a + b) / 2); });
  if (disturbance(scene)) key("\u2212u: the disturbance it resists least", [&paint](Vec2 a, Vec2 b) {
    paint.colour(kWorst);
    arrow(paint, a, b);
  });
  if (has_step4_region(scene.construction())) key("step-4 region", [&paint, cr, u](Vec2 a, Vec2 b) {
    paint.colour(kStep4, 0.6);
    cairo_rectangle(cr, a.x(), a.y() - 5 * u, b.x() - a.x(), 10 * u);
    cairo_fill(cr);
  });
  return entries;
}

}  // namespace

std::vector<std::string> key_texts(const Scene& scene) {
  std::vector<std::string> texts;
  for (const KeyEntry& e : key_entries(scene)) texts.push_back(e.text);
  return texts;
}

void draw_legend(const Scene& scene) {
  const Painter& paint = scene.paint();
  const Layout& layout = scene.layout();
  paint.colour({0.975, 0.975, 0.975});
  cairo_rectangle(paint.cr(), layout.legend_x, 0, layout.width - layout.legend_x, layout.height);
  cairo_fill(paint.cr());
  paint.colour({0.8, 0.8, 0.8});
  paint.width(1);
  paint.segment({layout.legend_x, 0}, {layout.legend_x, layout.height});
  const std::vector<KeyEntry> entries = key_entries(scene);
  const double room = std::max(100.0, 16.0 * double(entries.size()) + 4);  // for the key, 16 a line
  const double bottom = layout.height - room * paint.u();
  draw_key(scene, entries, std::max(draw_summary(scene, bottom), bottom) + 8 * paint.u());
}

}  // namespace fcregions::figure
