#pragma once
// The roles of Algorithm 2's four forces (algorithm2.hpp), indices into
// Subspace::forces: h, k, i, j = 0, 1, 2, 3. sigma's concurrency is that of
// f_h, f_k, f_i (X), epsilon's that of f_h, f_k, f_j (Y).

#include <array>
#include <cstddef>

namespace fcregions {

inline constexpr std::array<std::size_t, 3> kSigmaRoles{0, 1, 2};    // h, k, i
inline constexpr std::array<std::size_t, 3> kEpsilonRoles{0, 1, 3};  // h, k, j

}  // namespace fcregions
