#pragma once
// The construction in a result's figure (figure.cpp, Construction in
// figure.hpp): the step-4 region shaded, the lines of action and the
// concurrency points X and Y where they meet.

#include <string>

#include "figures/figure_scene.hpp"

namespace fcregions::figure {

// Whether there is a step-4 region to draw (a polygon of three vertices or more).
bool has_step4_region(const Construction& construction);
void draw_step4_region(const Scene& scene);

// The pen of the lines of action through a concurrency point: dash-dotted
// for Y, dashed for the others.
void line_of_action_pen(const Painter& paint, const std::string& point);
// Each line of action across the drawing area, with a dot where its force
// is applied.
void draw_lines_of_action(const Scene& scene);

// Each concurrency point there is, as a dot on a white disk, labelled above
// right with its name.
void draw_concurrency_points(const Scene& scene);

}  // namespace fcregions::figure
