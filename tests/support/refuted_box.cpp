#include "support/refuted_box.hpp"

#include <catch2/catch.hpp>
#include <sstream>

#include "fcregions/closure.hpp"

namespace fcregions::test {
namespace {

// The counter-example is a grasp of the box, and not FC.
void check_counter_example(const ClosureModel& closure, const std::vector<Interval>& box, const ClosureVerdict& v,
                           bool at_corner) {
  REQUIRE(v.counter_example.size() == box.size());
  for (std::size_t i = 0; i < box.size(); ++i) {
    CHECK(v.counter_example[i] >= box[i].lo);
    CHECK(v.counter_example[i] <= box[i].hi);
    if (at_corner) CHECK((v.counter_example[i] == box[i].lo || v.counter_example[i] == box[i].hi));
  }
  CHECK(grasp_verdict(closure.model(), v.counter_example).closure != Closure::fc);
  CHECK(closure.test(v.counter_example) != Closure::fc);
}

}  // namespace

void check_refuted(const ClosureModel& closure, const std::vector<Interval>& box, const std::string& what) {
  std::ostringstream os;
  os.precision(17);
  for (const Interval& iv : box) os << "[" << iv.lo << ", " << iv.hi << "] ";
  INFO(what << ": box " << os.str());
  const ClosureVerdict fast = closure.certify(box);
  CHECK(fast.closure == Closure::not_fc);
  if (fast.closure == Closure::not_fc) check_counter_example(closure, box, fast, true);
  const ClosureVerdict lp = certify_box(closure.model(), box);
  CHECK(lp.closure == Closure::not_fc);
  if (lp.closure == Closure::not_fc) check_counter_example(closure, box, lp, false);
}

}  // namespace fcregions::test
