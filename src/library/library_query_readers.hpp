#pragma once
// The two readers behind query_library (library_query.cpp): an SQLite
// library's (library_query_sqlite.cpp) and a JSON Lines library's
// (library_query_jsonl.cpp), and the checks they share.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "library/library_query.hpp"
#include "model/smooth_faces.hpp"

namespace fcregions {

using OnRow = std::function<void(const QueryRow&)>;

QueryAnswer query_sqlite(const LibraryQuery& query, const OnRow& on_row);
QueryAnswer query_jsonl(const LibraryQuery& query, const OnRow& on_row);

// Each distinct edge the query names, and how many fingers it must hold at least.
std::map<std::size_t, std::size_t> fingers_on(const LibraryQuery& query);

// The fingers the query asks for, by the place that holds each edge it
// names: the edge itself on a library on edges; on a library of
// `library --faces`, the face (its first edge) that holds it, as
// `place_of(edge)` says, so that two named edges of one face ask for two
// fingers on it. Nothing when some edge is on no place.
std::optional<std::map<std::size_t, std::size_t>> fingers_on_places(
    const std::map<std::size_t, std::size_t>& on, const std::function<std::optional<std::size_t>(std::size_t)>& place_of);

// Whether the face `span` holds edge e (a face [first, last] with last < first wraps around vertex 0).
inline bool holds(const FaceSpan& span, std::size_t e) {
  return span.first <= span.last ? span.first <= e && e <= span.last : e >= span.first || e <= span.last;
}

// Throws InputError(query.edges_field, ...) when the query asks for more
// fingers than the library's assignments have, or for an edge of none of
// them: one >= edge_count, which `edges` describes ("E is not an edge of
// the library's object, which has 24 (0 to 23)").
void check_edges(const LibraryQuery& query, std::size_t fingers, std::size_t edge_count, const std::string& edges);

// The warning for a library that holds `held` lines where its run has
// `expected` assignments ("" when they are equal): `of` names the run ("its
// shards"), `causes` what leaves lines out ("an interrupted run, or library --top").
std::string missing_lines(std::uint64_t held, std::uint64_t expected, const std::string& of, const std::string& causes);

}  // namespace fcregions
