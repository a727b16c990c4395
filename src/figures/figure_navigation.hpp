#pragma once
// What lets a reader map a result's numbers to its figure (figure.cpp): the
// vertex numbers, where s = 0 is on each edge a finger uses and which way s
// grows, and the s value of each region end.

#include "figures/figure_scene.hpp"

namespace fcregions::figure {

// v0, v1, ... just outside each vertex.
void draw_vertex_numbers(const Scene& scene);
// On each edge a finger uses, an arrow from its start (s = 0) along it,
// just inside the polygon.
void draw_s_arrows(const Scene& scene);
// At each region end, its s value outside the edge, beyond the end's tick.
void draw_end_values(const Scene& scene);

}  // namespace fcregions::figure
