#pragma once
// The dependent sets one at a time, in the order of dependent_rows (the
// lexicographic order of their members), each made by the same operations
// (set_numbers.hpp), so to the bit the same rows: for a reader that wants
// the first few sets of that order with some property, where the property
// does not narrow them down by much (docs/theory.md section 12.1: many sets
// tied at the length cap, or counting at a corner). A triple {a, b, c}
// reads the numbers of its pairs (b, c), (c, a) and (a, b): those of
// (c, a) are kept for the current a, those of (a, b) for the current b,
// and (b, c)'s computed for the triple (a table of every pair, filled as
// read, cost a fresh process more in page faults than it saved: n^2
// entries, 390 KB at 128 forces, touched a row a page).

#include <cstdint>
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
  const PairNumber& into_a(std::size_t c);  // (c, a)'s numbers
  bool pair_set(SetRow& out);
  bool triple_set(std::size_t c, SetRow& out);
  void start_triples();

  const GraspModel* model_;
  SideView sides_;
  std::size_t n_;
  std::vector<PairNumber> into_a_;  // (c, a)'s numbers at [c], for the current a, once known
  std::vector<bool> known_;         // which of them are
  PairNumber ab_{};                 // (a, b)'s
  // Where the enumeration is: the pair (a, b), whether its own set was
  // tried, and the bits of the thirds c > b left in word w.
  std::size_t a_ = 0, b_ = 1, w_ = 0;
  bool pair_tried_ = false;
  std::int8_t side_ = 0;
  std::uint64_t bits_ = 0;
  std::size_t made_ = 0;
};

}  // namespace fcregions
