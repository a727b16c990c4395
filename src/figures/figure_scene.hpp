#pragma once
// What every part of a result's figure (figure.cpp) draws from: the problem
// and result, what is read from them (the grasp model, the construction,
// the fixed ends, the hand's chains), the painter, the page's layout and the
// map from object to device coordinates that frames the object: the
// polygon, its centre of mass, and what lies near it (the construction, the
// hand's bases and elbows); workspace circles may leave the frame
// (figure_limits.hpp marks where).

#include <cairo.h>

#include <vector>

#include "fcregions/figure.hpp"
#include "fcregions/problem.hpp"
#include "figures/figure_hand.hpp"
#include "figures/figure_paint.hpp"

namespace fcregions::figure {

struct Layout {
  double width, height;  // canvas
  double legend_x;       // the legend column starts here
  double margin;         // around the object, room for labels
};

class Scene {
 public:
  Scene(const Problem& problem, const Result& result, cairo_t* cr, const FigureOptions& options);

  const Problem& problem() const { return problem_; }
  const Result& result() const { return result_; }
  const GraspModel& model() const { return model_; }
  const Construction& construction() const { return construction_; }
  const std::vector<FixedEnd>& fixed() const { return fixed_; }
  const std::vector<Chain>& chains() const { return chains_; }
  const Painter& paint() const { return paint_; }
  const Layout& layout() const { return layout_; }
  const View& view() const { return view_; }

  // The device point at s along the finger's edge (or face), and the edge's
  // (on a face: the edge's at s) outward unit normal in device coordinates.
  Vec2 at(std::size_t finger, double s) const;
  Vec2 outward(std::size_t finger) const;
  Vec2 outward(std::size_t finger, double s) const;
  // Whether a device point is on the visible part of the canvas: left of
  // the legend column (where the object's part is clipped).
  bool visible(const Vec2& device) const {
    return device.x() >= 0 && device.x() <= layout_.legend_x && device.y() >= 0 && device.y() <= layout_.height;
  }
  // Beyond the canvas from any point on it, in device units.
  double far() const { return 4 * (layout_.width + layout_.height); }

 private:
  View fit() const;

  const Problem& problem_;
  const Result& result_;
  GraspModel model_;
  Construction construction_;
  std::vector<FixedEnd> fixed_;
  std::vector<Chain> chains_;
  Painter paint_;
  Layout layout_;
  View view_;  // last: fit() reads the others
};

}  // namespace fcregions::figure
