#pragma once
// The legend column of a result's figure (figure.cpp): what was solved and
// found, each finger's region, and at the bottom the key to the marks.

#include "figures/figure_scene.hpp"

namespace fcregions::figure {

void draw_legend(const Scene& scene);

}  // namespace fcregions::figure
