#pragma once
// The legend column of a result's figure (figure.cpp): what was solved and
// found, each finger's region, and at the bottom the key to the marks.

#include <string>
#include <vector>

#include "figures/figure_scene.hpp"

namespace fcregions::figure {

void draw_legend(const Scene& scene);

// The key's lines, top down: one per kind of mark the canvas shows (a
// concurrency point off the visible canvas is not listed, a workspace
// circle that leaves it is, with its mark).
std::vector<std::string> key_texts(const Scene& scene);

}  // namespace fcregions::figure
