#pragma once
// What holds a point's regions on the trade-off curve (Binding,
// tradeoff.hpp): the dependent sets of the method's details at q = 0, the
// worst facets of the corners that bind at q > 0. Internal.

#include "closure/closure_model.hpp"
#include "fcregions/result.hpp"
#include "fcregions/tradeoff.hpp"

namespace fcregions {

// The binding of r, a found result at min_quality q (torque scale rho).
Binding binding_of(const ClosureModel& closure, double rho, double q, const Result& r);

}  // namespace fcregions
