#pragma once
// The hand in a result's figure (figure.cpp): each two-link finger's
// kinematic chain, base - elbow - fingertip. A finger whose workspace is an
// annulus (inner radius r > 0, radius R) is a two-link finger based at its
// centre (docs/kinematics.md, section 1): links l1 = (R + r) / 2 from the
// base and l2 = (R - r) / 2, the lengths the hand block's links give back
// (the loader keeps the annulus, not the links; either order reaches the
// same annulus, and the longer is drawn first). A disk workspace is any
// reach, so it is not drawn as a chain.

#include <optional>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "figures/figure_paint.hpp"

namespace fcregions::figure {

class Scene;

struct Chain {
  std::size_t finger = 0;
  Vec2 base, elbow, tip;  // object coordinates
};

// The chain of finger `finger` reaching `tip`: the elbow on the side of the
// base-to-tip line away from `away` (the centre of mass, so that the links
// bend away from the object); nothing for a finger without an annulus or a
// tip it cannot reach.
std::optional<Chain> chain_to(const Problem& problem, std::size_t finger, const Vec2& tip, const Vec2& away);

// The chain of every finger with an annulus to the middle of its region;
// none for a result without regions.
std::vector<Chain> hand_chains(const Problem& problem, const Result& result);

// The pen of a link, in its finger's colour.
void link_pen(const Painter& paint, std::size_t finger);
// Each chain: the two links, and the elbow and the fingertip as small rings.
void draw_hand(const Scene& scene);

}  // namespace fcregions::figure
