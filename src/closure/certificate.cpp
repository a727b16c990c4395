#include "closure/certificate.hpp"

#include "constraints/constraints.hpp"
#include "fcregions/closure.hpp"

namespace fcregions {

bool passes_certificates(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& box) {
  // The certificates only see boxes within the constraints (one finite,
  // ordered, allowed interval per finger), so no NaN reaches them.
  return !constraint_violation(problem, box) && closure.certify(box).closure != Closure::not_fc &&
         certify_box(closure.model(), box).closure != Closure::not_fc;
}

}  // namespace fcregions
