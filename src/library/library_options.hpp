#pragma once
// The rules of a library run's options (docs/library.md), stated once for
// every front end: `fcregions library` checks its options by them (the
// parser's validators, src/cli/main.cpp, and run_library, which knows the
// object), and so does Python's fcregions.library (python/bind_libraries.cpp).
// Each check returns "" for a value it accepts, else what is wrong with it
// ("must be at least 1"), which the front end puts after the option's name
// ("--fingers: ...", "fingers: ...").

#include <cstddef>
#include <cstdint>
#include <string>

namespace fcregions {

// Enumerating more than this many assignments would take more memory than a
// library run should; a shard does not help, since every shard enumerates
// them all.
inline constexpr std::uint64_t kMaxLibraryAssignments = 10'000'000;

// At least 1 finger, and at most kMaxLibraryAssignments assignments of them
// to `edge_count` edges (`places`: "faces" for library --faces).
std::string fingers_error(std::size_t fingers, std::size_t edge_count, const std::string& places = "edges");
// --faces DEG: a turning angle from 0 to 180 degrees (faces --max-turn's range).
std::string max_turn_error(double degrees);
// One of the methods' names (a library runs one method: not "all").
std::string method_error(const std::string& name);
// A friction from 0 to kMaxFriction.
std::string friction_error(double friction);
// A shard I/K, 1 <= I <= K.
std::string shard_error(const std::string& text);
// none, summary or full.
std::string details_error(const std::string& name);
// A finite threshold >= 0 on epsilon.
std::string min_quality_error(double min_quality);

}  // namespace fcregions
