// The trade-off curve's figure (tradeoff.hpp): min length against q. Over
// each interval (q_k, q_k+1] the maximal min length lies between the lower
// envelope at q_k+1 and the upper envelope at q_k (both non-increasing), so
// the envelopes are drawn as staircases bounding a shaded band; the raw
// per-point lower bounds are dots, the raw upper bounds rings, and each
// knee is a numbered mark whose binding facets the legend names.

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "fcregions/figure.hpp"
#include "fcregions/tradeoff.hpp"
#include "figures/figure_paint.hpp"

namespace fcregions {
namespace {

using figure::kInk;
using figure::kMuted;
using figure::kPalette;
using figure::Painter;
using figure::Rgb;

constexpr Rgb kLower = kPalette[0];
constexpr Rgb kUpper = kPalette[3];
constexpr Rgb kKnee = kPalette[2];
constexpr double kTextSize = 12, kSmallText = 10.5, kLineHeight = 16;

class CurvePlot {
 public:
  CurvePlot(const Tradeoff& curve, cairo_t* cr, int width, int height) : curve_(curve), paint_(cr, 1.0) {
    std::size_t knees = 0;
    for (const TradeoffPoint& p : curve.points) {
      top_ = std::max({top_, p.lower.value_or(0.0), p.upper.value_or(0.0), p.lower_envelope});
      knees += p.knee;
    }
    q_max_ = curve.points.back().q > 0 ? curve.points.back().q : 1.0;
    if (!(top_ > 0)) top_ = 1.0;
    top_ *= 1.08;
    const double legend_height = kLineHeight * (knees + 1) + 20;
    plot_ = {80, 50, width - 110.0, height - 120.0 - legend_height};
  }

  void draw() const {
    cairo_t* cr = paint_.cr();
    paint_.colour({1, 1, 1});
    cairo_paint(cr);
    title();
    band();
    axes();
    staircases();
    marks();
    legend();
  }

 private:
  struct Rect {
    double x, y, w, h;
  };
  Vec2 at(double q, double length) const {
    return {plot_.x + plot_.w * q / q_max_, plot_.y + plot_.h * (1 - length / top_)};
  }
  const std::vector<TradeoffPoint>& points() const { return curve_.points; }

  void title() const {
    paint_.colour(kInk);
    paint_.text(curve_.problem + " (" + curve_.method + "): the longest regions whose every grasp has quality >= q",
                {plot_.x, 22}, 14, true);
  }

  // Between the staircases: where the maximal min length is known to lie.
  void band() const {
    std::vector<Vec2> outline;
    for (std::size_t k = 0; k + 1 < points().size(); ++k) {
      if (!points()[k].upper_envelope) return;
      const double u = *points()[k].upper_envelope;
      outline.push_back(at(points()[k].q, u));
      outline.push_back(at(points()[k + 1].q, u));
    }
    for (std::size_t k = points().size() - 1; k > 0; --k) {
      outline.push_back(at(points()[k].q, points()[k].lower_envelope));
      outline.push_back(at(points()[k - 1].q, points()[k].lower_envelope));
    }
    paint_.colour(kLower, 0.12);
    paint_.path(outline);
    cairo_fill(paint_.cr());
  }

  void axes() const {
    paint_.colour(kInk);
    paint_.width(1);
    paint_.segment(at(0, 0), at(q_max_, 0));
    paint_.segment(at(0, 0), at(0, top_));
    for (const bool horizontal : {true, false}) {
      const double range = horizontal ? q_max_ : top_;
      const double step = figure::round_down_nicely(range / 5);
      for (double v = 0; v <= range * (1 + 1e-9); v += step) {
        const Vec2 p = horizontal ? at(v, 0) : at(0, v);
        const Vec2 tick = horizontal ? Vec2(0, 5) : Vec2(-5, 0);
        paint_.colour(kInk);
        paint_.segment(p, p + tick);
        paint_.text(format_number(v, 3), p + 2 * tick, kSmallText, false, horizontal ? 0.5 : 1, horizontal ? 0 : 0.5);
        paint_.colour(kMuted, 0.25);
        paint_.segment(p, horizontal ? at(v, top_) : at(q_max_, v));
      }
    }
    paint_.colour(kInk);
    paint_.text("q: worst Ferrari-Canny epsilon over the regions (q_max " + format_number(curve_.q_max.epsilon, 4) +
                    ", the best grasp found)",
                {plot_.x + plot_.w / 2, plot_.y + plot_.h + 38}, kTextSize, false, 0.5, 0);
    cairo_save(paint_.cr());
    cairo_translate(paint_.cr(), plot_.x - 58, plot_.y + plot_.h / 2);
    cairo_rotate(paint_.cr(), -figure::kPi / 2);
    paint_.text("min length (problem units)", {0, 0}, kTextSize, false, 0.5, 0.5);
    cairo_restore(paint_.cr());
  }

  void staircases() const {
    std::vector<Vec2> lower{at(0, points().front().lower_envelope)}, upper;
    for (std::size_t k = 0; k + 1 < points().size(); ++k) {
      const double l = points()[k + 1].lower_envelope;
      lower.push_back(at(points()[k].q, l));
      lower.push_back(at(points()[k + 1].q, l));
      if (const auto& u = points()[k].upper_envelope) {
        upper.push_back(at(points()[k].q, *u));
        upper.push_back(at(points()[k + 1].q, *u));
      }
    }
    stroke(lower, kLower, false);
    stroke(upper, kUpper, true);
  }

  void stroke(const std::vector<Vec2>& line, const Rgb& colour, bool dashed) const {
    if (line.size() < 2) return;
    paint_.colour(colour);
    paint_.width(2);
    if (dashed) paint_.dash({6, 4});
    cairo_new_path(paint_.cr());
    for (const Vec2& p : line) cairo_line_to(paint_.cr(), p.x(), p.y());
    cairo_stroke(paint_.cr());
    paint_.solid();
  }

  void marks() const {
    std::size_t knee = 0;
    for (const TradeoffPoint& p : points()) {
      if (p.upper) {
        paint_.colour(kUpper);
        paint_.width(1.5);
        paint_.dot(at(p.q, *p.upper), 4.5);
        cairo_stroke(paint_.cr());
      }
      if (p.lower) {
        paint_.colour(kLower);
        paint_.dot(at(p.q, *p.lower), 3.5);
        cairo_fill(paint_.cr());
      }
      if (p.knee) {
        const Vec2 c = at(p.q, p.lower.value_or(p.lower_envelope));
        paint_.colour(kKnee);
        paint_.width(1.5);
        paint_.dot(c, 7);
        cairo_stroke(paint_.cr());
        paint_.label_beyond(std::to_string(++knee), c, Vec2(0.7071, -0.7071), 9, kSmallText, kKnee);
      }
    }
  }

  void legend() const {
    double y = plot_.y + plot_.h + 70;
    const double x = plot_.x;
    auto swatch = [&](const Rgb& c, bool dashed, double from) {
      stroke({{from, y}, {from + 24, y}}, c, dashed);
      return from + 30;
    };
    double cursor = swatch(kLower, false, x);
    paint_.colour(kInk);
    paint_.text("certified lower bound (dots: each point; line: max from the right)", {cursor, y}, kSmallText);
    cursor = swatch(kUpper, true, x + plot_.w * 0.55);
    paint_.colour(kInk);
    paint_.text("proven upper bound (rings; line: min from the left)", {cursor, y}, kSmallText);
    const TradeoffPoint& first = points().front();
    y += kLineHeight + 4;
    paint_.text("q = 0: " + (first.binds ? first.binds->label : std::string("no regions")), {x, y}, kSmallText);
    std::size_t knee = 0;
    for (const TradeoffPoint& p : points()) {
      if (!p.knee) continue;
      y += kLineHeight;
      paint_.colour(kKnee);
      paint_.text(std::to_string(++knee) + ":", {x, y}, kSmallText, true);
      paint_.colour(kInk);
      paint_.text("from q = " + format_number(p.q, 4) + ", " + p.binds->label, {x + 22, y}, kSmallText);
    }
  }

  const Tradeoff& curve_;
  Painter paint_;
  double q_max_ = 1.0, top_ = 0.0;
  Rect plot_{};
};

}  // namespace

void write_tradeoff_figure(const Tradeoff& curve, const std::string& path, const FigureOptions& options) {
  figure::paint_to_file(path, options.width, options.height, options.dpi,
                        [&](cairo_t* cr) { CurvePlot(curve, cr, options.width, options.height).draw(); });
}

}  // namespace fcregions
