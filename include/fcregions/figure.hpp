#pragma once
// The figure of a result, as the paper's Fig. 5 draws it: the polygon and
// its centre of mass, each finger's region as a thick coloured segment
// labelled with its finger, the friction cones (or normals) at the region
// ends, the lines of action of the construction with their concurrency
// points X and Y, the step-4 region shaded, and a legend.
//
// Widths, marks and labels are sized in device units and the object is
// fitted to the canvas, so a 1 mm part and a 10 m one look alike; a scale
// bar gives the size. One code path (cairo) writes SVG, PNG and PDF.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "fcregions/tradeoff.hpp"

namespace fcregions {

enum class FigureFormat { svg, png, pdf };
// By the file's extension (case-insensitive); nothing for any other.
std::optional<FigureFormat> figure_format(const std::string& path);

// The canvas: width x height in px (SVG; points for PDF). A PNG has dpi /
// 96 pixels per px, the drawing scaled to fit; SVG and PDF are vector and
// take no dpi (96 px to the inch, CSS's).
struct FigureOptions {
  int width = 960;
  int height = 720;
  double dpi = 96;
};
constexpr double kReferenceDpi = 96;
// A PNG's pixels along a side of `px` px at `dpi` (rounded to nearest).
inline int png_pixels(int px, double dpi) { return static_cast<int>(std::lround(px * dpi / kReferenceDpi)); }

// The construction a method reports in Result::details, in object
// coordinates: Algorithm 2's X and Y with the lines of action of f_h, f_k, f_i
// and f_h, f_k, f_j (heuristic, optimize: their subspace and choices), or
// global's two bounding sets at the low and high corner grasps (drawn as X
// and Y). construction.cpp lists the fields read.
// What a method does not report (lp reports none) is not drawn.
struct LineOfAction {
  std::string force;  // primitive label, e.g. "2l" (problem.hpp)
  Vec2 point;         // where it is applied
  Vec2 direction;     // unit
};
struct ConcurrencyPoint {
  std::string name;  // "X" or "Y"
  std::optional<Vec2> point;
  std::vector<LineOfAction> lines;
};
struct Construction {
  std::vector<ConcurrencyPoint> points;
  std::vector<Vec2> step4_region;  // polygon, possibly empty
};
Construction construction_of(const Problem& problem, const Result& result);

// A region end that a kinematic limit holds in place (drawn as a mark): the
// end lies within tol::kConstraint * L of a boundary of its finger's allowed
// set (Problem::allowed_pieces) that is not an end of the edge (a reach or a
// workspace circle), or a distance limit is active there, within the same
// slack (docs/kinematics.md section 3): the end is in a corner pair at the
// distance `max` (the box's largest distance is at its corners), or its
// distance to the other region is `min` > 0, or it is the other region's
// end nearest to such an end.
enum class FixedBy { allowed_set, distance };
struct FixedEnd {
  std::size_t finger = 0;
  double s = 0.0;  // the end (Region::s.lo or .hi)
  FixedBy by = FixedBy::allowed_set;
};
// Every fixed end of the result's regions, each end at most once per cause:
// those the allowed sets fix in region order, then those the distance limits
// fix in the problem's order; none for a result without regions.
std::vector<FixedEnd> fixed_ends(const Problem& problem, const Result& result);

// Whether this build draws figures: the CMake option FCREGIONS_FIGURES,
// which needs cairo. Without it, write_figure throws OutputError.
bool figures_available();

// Draws `result` for `problem` into `path`, in the format of its extension.
// Throws InputError (field "path") for an unknown extension, and
// OutputError when the file cannot be written.
void write_figure(const Problem& problem, const Result& result, const std::string& path,
                  const FigureOptions& options = {});
// The same drawing as SVG text (what write_figure writes to a .svg file),
// for a page that holds figures inline (the HTML report). OutputError
// without figures.
std::string figure_svg(const Problem& problem, const Result& result, const FigureOptions& options = {});

// The figure: min length against q, the raw lower bounds as dots, the
// envelopes as lines (upper dashed), the knees labelled with what binds
// (figure.hpp's formats; OutputError without figures or when the file
// cannot be written, InputError for an unknown extension).
// options.width and height default to 960 x 600 here.
void write_tradeoff_figure(const Tradeoff& curve, const std::string& path,
                           const FigureOptions& options = {960, 600, kReferenceDpi});

}  // namespace fcregions
