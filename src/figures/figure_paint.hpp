#pragma once
// The drawing primitives of the figures (figure.cpp): colours, the map from
// object to device coordinates, and a painter over a cairo context whose
// widths, marks and text sizes are in device units scaled by one unit `u`.

#include <cairo.h>

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <string>
#include <vector>

#include "fcregions/geometry.hpp"

namespace fcregions::figure {

struct Rgb {
  double r, g, b;
};
// Tableau 10: ten colours distinct at a glance; finger i takes colour i mod 10.
constexpr Rgb kPalette[] = {{0.122, 0.467, 0.706}, {1.000, 0.498, 0.055}, {0.173, 0.627, 0.173},
                            {0.839, 0.153, 0.157}, {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294},
                            {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}, {0.737, 0.741, 0.133},
                            {0.090, 0.745, 0.812}};
inline Rgb finger_colour(std::size_t i) { return kPalette[i % std::size(kPalette)]; }
constexpr double kPi = 3.14159265358979323846;
constexpr Rgb kInk{0.15, 0.15, 0.15};
constexpr Rgb kMuted{0.45, 0.45, 0.45};
constexpr Rgb kStep4{1.0, 0.78, 0.30};
constexpr Rgb kFixed{0.0, 0.0, 0.0};  // the mark of a region end a limit fixes
constexpr Rgb kWorst{0.8, 0.0, 0.4};  // the worst-case grasp of a min_quality result

// Object coordinates to device coordinates: uniform scale, y up, the box
// [lo, hi] centred in the rectangle (x0, y0, w, h).
class View {
 public:
  View(const Vec2& lo, const Vec2& hi, double x0, double y0, double w, double h) {
    const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
    k_ = std::min(w / size.x(), h / size.y());
    world_ = (lo + hi) / 2;
    device_ = Vec2(x0 + w / 2, y0 + h / 2);
  }
  Vec2 operator()(const Vec2& p) const {
    return {device_.x() + (p.x() - world_.x()) * k_, device_.y() - (p.y() - world_.y()) * k_};
  }
  static Vec2 direction(const Vec2& d) { return {d.x(), -d.y()}; }
  double scale() const { return k_; }  // device units per object unit

 private:
  double k_ = 1;
  Vec2 world_, device_;
};

class Painter {
 public:
  Painter(cairo_t* cr, double unit) : cr_(cr), u_(unit) {}
  double u() const { return u_; }
  cairo_t* cr() const { return cr_; }

  void colour(const Rgb& c, double alpha = 1.0) const { cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha); }
  void width(double w) const { cairo_set_line_width(cr_, w * u_); }
  void dash(std::initializer_list<double> pattern) const {
    std::vector<double> d;
    for (double x : pattern) d.push_back(x * u_);
    cairo_set_dash(cr_, d.data(), static_cast<int>(d.size()), 0);
  }
  void solid() const { cairo_set_dash(cr_, nullptr, 0, 0); }
  void segment(const Vec2& a, const Vec2& b) const {
    cairo_move_to(cr_, a.x(), a.y());
    cairo_line_to(cr_, b.x(), b.y());
    cairo_stroke(cr_);
  }
  void path(const std::vector<Vec2>& points) const {
    cairo_new_path(cr_);
    for (const Vec2& p : points) cairo_line_to(cr_, p.x(), p.y());
    cairo_close_path(cr_);
  }
  void dot(const Vec2& c, double radius) const {
    cairo_new_path(cr_);
    cairo_arc(cr_, c.x(), c.y(), radius * u_, 0, 2 * kPi);
  }
  // Text whose box is placed by (ax, ay) in [0, 1]: 0 left/top, 1 right/bottom.
  void text(const std::string& s, const Vec2& at, double size, bool bold = false, double ax = 0,
            double ay = 0.5) const {
    const cairo_text_extents_t e = extents(s, size, bold);
    cairo_move_to(cr_, at.x() - e.x_bearing - ax * e.width, at.y() - e.y_bearing - ay * e.height);
    cairo_show_text(cr_, s.c_str());
  }
  // Text just beyond `at` in the unit direction `away`: the side of its box
  // that faces back towards `at` sits `gap` from it.
  void text_beyond(const std::string& s, const Vec2& at, const Vec2& away, double gap, double size,
                   bool bold = false) const {
    text(s, at + gap * u_ * away, size, bold, 0.5 - 0.5 * away.x(), 0.5 - 0.5 * away.y());
  }
  // text_beyond in `ink` over a pale box, readable where it crosses lines.
  void label_beyond(const std::string& s, const Vec2& at, const Vec2& away, double gap, double size,
                    const Rgb& ink) const {
    const cairo_text_extents_t e = extents(s, size, false);
    const Vec2 p = at + gap * u_ * away;
    const double ax = 0.5 - 0.5 * away.x(), ay = 0.5 - 0.5 * away.y(), pad = 2 * u_;
    cairo_new_path(cr_);
    cairo_rectangle(cr_, p.x() - ax * e.width - pad, p.y() - ay * e.height - pad, e.width + 2 * pad,
                    e.height + 2 * pad);
    colour({1, 1, 1}, 0.8);
    cairo_fill(cr_);
    colour(ink);
    text_beyond(s, at, away, gap, size);
  }
  double text_width(const std::string& s, double size, bool bold = false) const {
    return extents(s, size, bold).x_advance;
  }

 private:
  // Selects the font (size in units) and measures `s` in it.
  cairo_text_extents_t extents(const std::string& s, double size, bool bold) const {
    cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size * u_);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e;
  }

  cairo_t* cr_;
  double u_;
};

// The largest 1, 2 or 5 times a power of ten not above x (x > 0).
double round_down_nicely(double x);

// Draws with `draw` onto a width x height canvas written to `path` in the
// format of its extension (SVG in px, PNG of png_pixels at `dpi`, the
// drawing scaled to it, PDF). Throws InputError (field
// "path") for an unknown extension and OutputError when cairo cannot
// write the file.
void paint_to_file(const std::string& path, int width, int height, double dpi,
                   const std::function<void(cairo_t*)>& draw);

// The same drawing as SVG text (px units), held in memory; throws
// OutputError when cairo fails.
std::string paint_to_svg(int width, int height, const std::function<void(cairo_t*)>& draw);

// Words of `s` broken into lines no wider than `width` device units.
std::vector<std::string> wrap(const Painter& p, const std::string& s, double size, double width);

}  // namespace fcregions::figure
