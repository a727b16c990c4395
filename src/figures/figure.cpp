// A result's figure (figure.hpp): its layers drawn in order, bottom up, the
// object's part clipped to the left of the legend column.
#include "fcregions/figure.hpp"

#include <cairo.h>

#include "figures/figure_construction.hpp"
#include "figures/figure_hand.hpp"
#include "figures/figure_legend.hpp"
#include "figures/figure_limits.hpp"
#include "figures/figure_navigation.hpp"
#include "figures/figure_object.hpp"
#include "figures/figure_paint.hpp"
#include "figures/figure_quality.hpp"
#include "figures/figure_scene.hpp"

namespace fcregions {
namespace {

using namespace figure;

void draw(const Scene& scene) {
  cairo_t* cr = scene.paint().cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, scene.layout().legend_x, scene.layout().height);
  cairo_clip(cr);
  fill_polygon(scene);
  draw_step4_region(scene);
  outline_polygon(scene);
  draw_vertex_numbers(scene);
  draw_s_arrows(scene);
  draw_workspaces(scene);
  draw_hand(scene);
  draw_lines_of_action(scene);
  draw_cones(scene);
  draw_distance_limits(scene);
  draw_regions(scene);
  draw_fixed_ends(scene);
  draw_end_values(scene);
  draw_centre_of_mass(scene);
  draw_worst_grasp(scene);
  draw_concurrency_points(scene);
  draw_scale_bar(scene);
  cairo_restore(cr);
  draw_legend(scene);
}

}  // namespace

bool figures_available() { return true; }

void write_figure(const Problem& problem, const Result& result, const std::string& path,
                  const FigureOptions& options) {
  figure::paint_to_file(path, options.width, options.height, options.dpi,
                        [&](cairo_t* cr) { draw(Scene(problem, result, cr, options)); });
}

std::string figure_svg(const Problem& problem, const Result& result, const FigureOptions& options) {
  return figure::paint_to_svg(options.width, options.height,
                              [&](cairo_t* cr) { draw(Scene(problem, result, cr, options)); });
}

}  // namespace fcregions
