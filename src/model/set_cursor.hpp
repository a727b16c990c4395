#pragma once
// The dependent sets one at a time, in the order of dependent_rows (the
// lexicographic order of their members), each made by the same operations
// (set_numbers.hpp), so to the bit the same rows: for a reader that wants
// the first few sets of that order with some property, where the property
// does not narrow them down by much (docs/theory.md section 12.1: many sets
// tied at the length cap, or counting at a corner). Each pair of primitives'
// numbers is computed the first time a set needs it.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "model/set_finder.hpp"
#include "model/set_numbers.hpp"
#include "model/side_table.hpp"

namespace fcregions {

class SetCursor {
 public:
  // `model` and `sides` (its side table) must outlive the cursor.
  SetCursor(const GraspModel& model, const SideTable& sides);

  // The next set after the last one returned; nothing past the last set.
  std::optional<SetRow> next();
  // How many sets it has returned.
  std::size_t made() const { return made_; }

 private:
  const PairNumber& pair(std::size_t x, std::size_t y);
  bool pair_set(SetRow& out);
  bool triple_set(std::size_t c, SetRow& out);
  void start_triples();

  const GraspModel* model_;
  SideView sides_;
  std::size_t n_;
  std::unique_ptr<PairNumber[]> pairs_;  // pair(x, y) at [x * n + y], once known
  std::vector<std::uint64_t> known_;     // which of them are
  // Where the enumeration is: the pair (a, b), whether its own set was
  // tried, and the bits of the thirds c > b left in word w.
  std::size_t a_ = 0, b_ = 1, w_ = 0;
  bool pair_tried_ = false;
  std::int8_t side_ = 0;
  std::uint64_t bits_ = 0;
  std::size_t made_ = 0;
};

}  // namespace fcregions
