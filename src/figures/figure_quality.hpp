#pragma once
// The quality marks in a result's figure (figure.cpp): with a min_quality,
// the worst-case grasp (Result::quality) and the disturbance it resists
// least. Without a threshold the figure stays the paper's Fig. 5 (the
// result file has the quality).

#include <optional>

#include "figures/figure_scene.hpp"

namespace fcregions::figure {

// The worst-case grasp's quality, when the result has a threshold and a
// quality with a contact for every region; nullptr otherwise.
const BoxQuality* worst(const Result& result);

// The force part of -u, the disturbance the worst grasp resists least, as
// an arrow from the centre of mass in device units, 60 units long for a
// pure force (|u_f| = 1); nothing without a worst grasp or for an arrow
// shorter than its head (a torque: no arrow to see).
std::optional<Vec2> disturbance(const Scene& scene);

// A hollow ring in kWorst.
void worst_mark(const Painter& paint, const Vec2& at);
// A thick arrow from `from` to `to`, in the current colour.
void arrow(const Painter& paint, const Vec2& from, const Vec2& to);

// The worst grasp's contacts, and the disturbance from the centre of mass.
void draw_worst_grasp(const Scene& scene);

}  // namespace fcregions::figure
