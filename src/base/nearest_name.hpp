#pragma once
// The names a misspelt word was probably meant to be: the suggestion of
// every "unknown field" (files) and "unknown keyword argument" (Python)
// message, written once here.

#include <cstddef>
#include <string>
#include <vector>

namespace fcregions {

// The optimal-string-alignment distance (Damerau-Levenshtein without
// repeated edits of one substring): the fewest insertions, deletions,
// substitutions and swaps of two adjacent characters that turn a into b.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The names nearest to `word`, in the order given (each once), if within 2 edits of it
// (1 for a name of up to three characters: "ab" is no typo of "s"); none
// when no name is that near.
std::vector<std::string> nearest_names(const std::string& word, const std::vector<std::string>& names);

// "unknown WHAT", with ` (did you mean "friction"?)` (or `"min" or "max"`)
// when some of `names` is near `word`.
std::string unknown_name_message(const std::string& word, const std::vector<std::string>& names,
                                 const std::string& what = "field");

}  // namespace fcregions
