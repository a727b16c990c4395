#pragma once
// The rules of the command line's option values, as CLI11 validators, so
// that the parser refuses a value out of range before anything runs, with
// one line naming the option (`error: --fingers: must be at least 1`, exit
// status 2). Every option of every subcommand has one (main.cpp).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace fcregions::cli {

// A whole number in decimal, from `lo` to `hi`. It is handed on as its
// plain decimal digits, so that CLI11 never reads "010" as octal 8 or a
// negative number into an unsigned option as a huge one.
CLI::Validator whole_number(std::int64_t lo, std::int64_t hi = std::numeric_limits<std::int64_t>::max());

// A finite number from `lo` to `hi`; `why`, when given, follows the rule in
// the message ("must be a number from 0 to 10000 (the largest friction a
// problem accepts)"). It is handed on in hexadecimal, so that the option
// gets exactly the double checked here (an option's transform, not check).
CLI::Validator number(double lo = -std::numeric_limits<double>::infinity(),
                      double hi = std::numeric_limits<double>::infinity(), const std::string& why = "");

// One of `names` ("'fastest' is not one of heuristic, optimize, lp, global").
CLI::Validator one_of(const std::vector<std::string>& names);

// A value that `accepts` takes; `rule` says which in the message
// ("'3/2' is not I/K with 1 <= I <= K").
CLI::Validator accepted_by(std::function<bool(const std::string&)> accepts, const std::string& rule);

// A value that `check` accepts, its message the refusal: the rules the
// front ends share (library/library_options.hpp).
CLI::Validator checked_by(std::function<std::string(const std::string&)> check);
// A number, read as number() reads it, that `check` accepts.
CLI::Validator number_checked_by(std::function<std::string(double)> check, const std::string& description);

// An output file's path: not empty; "-" is standard output.
CLI::Validator output_path();

// A canvas size "WxH" (e.g. 1200x900), each side a whole number of px
// from `lo` to `hi`; handed on as its plain digits.
CLI::Validator canvas_size(int lo, int hi);

// A figure's path: .svg, .png or .pdf, in a build with figures.
CLI::Validator figure_path();

// The methods' names (Method), and "all" after them when `with_all`.
std::vector<std::string> method_names(bool with_all);

}  // namespace fcregions::cli
