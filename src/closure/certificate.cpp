#include "closure/certificate.hpp"

#include "closure/deciding_sets.hpp"
#include "constraints/constraints.hpp"
#include "fcregions/closure.hpp"

namespace fcregions {

bool passes_certificates(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& box) {
  // The certificates only see boxes within the constraints (one finite,
  // ordered, allowed interval per finger), so no NaN reaches them. The LP
  // starts from the sets that decided the corners (deciding_sets.hpp).
  if (constraint_violation(problem, box)) return false;
  DecidingSets deciding;
  return closure.certify(box, &deciding).closure != Closure::not_fc &&
         certify_box(closure.model(), box, deciding).closure != Closure::not_fc;
}

}  // namespace fcregions
