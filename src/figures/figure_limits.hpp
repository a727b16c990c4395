#pragma once
// The kinematic limits in a result's figure (figure.cpp): the workspaces
// (disks and annuli) with their centres, the fingers' bases; the distance
// limits between fingers; and the region ends a limit fixes (fixed_ends in
// figure.hpp).

#include <vector>

#include "figures/figure_scene.hpp"

namespace fcregions::figure {

// The dashed pen of a workspace circle.
void workspace_pen(const Painter& paint, const Rgb& colour);
// A finger's base: a small filled square.
void base_mark(const Painter& paint, const Vec2& at, const Rgb& colour);
// Where a circle (device centre c, radius r) crosses the border of the
// canvas [0, w] x [0, h], each side in turn (left, right, top, bottom).
std::vector<Vec2> frame_crossings(const Vec2& c, double r, double w, double h);
// How much of a circle (device centre, radius) the visible canvas shows
// (Scene::visible): all of it, a part (it leaves the frame), or none.
enum class InFrame { inside, leaves, beyond };
InFrame circle_in_frame(const Scene& scene, const Vec2& c, double r);
// The mark where a circle leaves the frame: a short solid tick across it.
void leaves_mark(const Painter& paint, const Vec2& at, const Vec2& radial, const Rgb& colour);
// Each finger's workspace, dashed in its colour: the disk's circle, or the
// annulus's two circles, with leaves_mark where a circle crosses the
// border of the frame; and its centre, the finger's base.
void draw_workspaces(const Scene& scene);

// The dotted line of a distance limit from a to b.
void distance_line(const Painter& paint, const Vec2& a, const Vec2& b);
// Each distance limit: a dotted line between the two fingers, labelled with
// its bounds at its middle.
void draw_distance_limits(const Scene& scene);

// A small filled triangle just outside the edge (`out`, unit), pointing at
// the end; `along` is the edge's unit direction.
void fixed_mark(const Painter& paint, const Vec2& end, const Vec2& out, const Vec2& along);
void draw_fixed_ends(const Scene& scene);

}  // namespace fcregions::figure
