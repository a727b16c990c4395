#pragma once
// The object in a result's figure (figure.cpp): the polygon with its edge
// numbers, the regions and the forces at their ends, the centre of mass
// and the scale bar.

#include "figures/figure_scene.hpp"

namespace fcregions::figure {

// The polygon's fill; and its outline with the edge numbers (just outside
// each edge's midpoint), drawn over what lies on the fill.
void fill_polygon(const Scene& scene);
void outline_polygon(const Scene& scene);

// The friction cone (or the normal, without friction) at both ends of every
// region, drawn inwards the way the finger pushes.
void draw_cones(const Scene& scene);

// Each region as a thick segment in its finger's colour with a tick across
// each end, labelled with its finger; without regions, each finger's edge
// pale.
void draw_regions(const Scene& scene);

void draw_centre_of_mass(const Scene& scene);

// A bar of a round length, about a fifth of the drawing area wide, at its
// lower left.
void draw_scale_bar(const Scene& scene);

}  // namespace fcregions::figure
