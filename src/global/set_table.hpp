#pragma once
// The dependent sets global has made so far (on demand, OnDemandOrder),
// each once, with its rows: the pair LPs read them by their index here. A
// set's key (set_key) orders sets as the enumeration of every set does (the
// lexicographic order of their members), which breaks ties between equal
// bounds as the set indices of that enumeration would.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "model/dependent_sets.hpp"
#include "model/set_finder.hpp"

namespace fcregions {

class SetTable {
 public:
  // The index of set k of `rows` here, or of `set`, added when it is new.
  std::size_t add(const DependentRows& rows, std::size_t k) {
    return add(rows.members[k], rows.torque[k], rows.cone[k]);
  }
  std::size_t add(const SetRow& set) { return add(set.members, set.torque, set.cone); }

  const DependentRows& rows() const { return rows_; }
  std::uint64_t key(std::size_t index) const { return keys_[index]; }

 private:
  std::size_t add(const SetMembers& members, const TorqueRow& torque, const TorqueRow& cone) {
    const auto [it, added] = index_.try_emplace(set_key(members), rows_.members.size());
    if (added) {
      rows_.members.push_back(members);
      rows_.torque.push_back(torque);
      rows_.cone.push_back(cone);
      keys_.push_back(it->first);
    }
    return it->second;
  }

  DependentRows rows_;
  std::vector<std::uint64_t> keys_;
  std::unordered_map<std::uint64_t, std::size_t> index_;
};

// Set k of `rows`, on its own.
inline SetRow set_row(const DependentRows& rows, std::size_t k) {
  return {rows.members[k], rows.torque[k], rows.cone[k]};
}

}  // namespace fcregions
