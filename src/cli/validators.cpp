#include "validators.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "base/number_text.hpp"
#include "fcregions/figure.hpp"
#include "fcregions/result.hpp"

namespace fcregions::cli {
namespace {

// "at least 1", "from 0 to 1024": the range of a rule, for its message.
std::string range_text(const std::string& lo, const std::string& hi, bool has_hi) {
  return has_hi ? "from " + lo + " to " + hi : "at least " + lo;
}

// Whether `text` spells a whole number in decimal: an optional '-', then digits.
bool is_whole(const std::string& text) {
  const std::size_t sign = !text.empty() && text[0] == '-' ? 1 : 0;
  return text.size() > sign && text.find_first_not_of("0123456789", sign) == std::string::npos;
}

// `value` in hexadecimal ("0x1.999999999999ap-4"), which CLI11 reads
// exactly. It reads a decimal text with strtold and rounds the long double
// to a double: rounded twice, a text near the middle between two doubles
// ended a unit in the last place away from the value checked here (a find
// of tests/fuzz/fuzz_options.cpp).
std::string exact_text(double value) {
  char digits[64];
  char* end = std::to_chars(digits, digits + sizeof digits, std::fabs(value), std::chars_format::hex).ptr;
  return (std::signbit(value) ? "-0x" : "0x") + std::string(digits, static_cast<std::size_t>(end - digits));
}

// Reads `text` as a number into `value` (out of double's range: infinite);
// returns "" or why it is not one.
std::string read_number(const std::string& text, double& value) {
  const std::size_t skip = !text.empty() && text[0] == '+' ? 1 : 0;
  const auto [end, error] = std::from_chars(text.data() + skip, text.data() + text.size(), value);
  if (text.size() == skip || error == std::errc::invalid_argument || end != text.data() + text.size())
    return "'" + text + "' is not a number";
  if (error != std::errc{}) value = text[0] == '-' ? -HUGE_VAL : HUGE_VAL;
  return "";
}

}  // namespace

CLI::Validator whole_number(std::int64_t lo, std::int64_t hi) {
  const bool has_hi = hi != std::numeric_limits<std::int64_t>::max();
  const std::string rule = "must be " + range_text(std::to_string(lo), std::to_string(hi), has_hi);
  auto check = [lo, hi, has_hi, rule](std::string& text) -> std::string {
    if (!is_whole(text)) return "'" + text + "' is not a whole number";
    std::int64_t value = 0;
    if (std::from_chars(text.data(), text.data() + text.size(), value).ec != std::errc{})  // beyond an int64
      return text[0] != '-' && !has_hi ? "'" + text + "' is too large" : rule;
    if (value < lo || value > hi) return rule;
    text = std::to_string(value);  // plain decimal digits: "010" is 10, not CLI11's octal 8
    return "";
  };
  return CLI::Validator(
      check, has_hi ? "INT in " + std::to_string(lo) + ".." + std::to_string(hi) : "INT >= " + std::to_string(lo));
}

CLI::Validator number(double lo, double hi, const std::string& why) {
  std::string rule = "must be a finite number";
  if (std::isfinite(lo) && std::isfinite(hi))
    rule = "must be a number from " + format_number(lo) + " to " + format_number(hi);
  else if (std::isfinite(lo))
    rule += " >= " + format_number(lo);
  if (!why.empty()) rule += " (" + why + ")";
  auto check = [lo, hi, rule](std::string& text) -> std::string {
    double value = 0;
    if (const std::string error = read_number(text, value); !error.empty()) return error;
    if (!std::isfinite(value) || value < lo || value > hi) return rule;
    text = exact_text(value);
    return "";
  };
  const std::string range = std::isfinite(hi)   ? "NUMBER in " + format_number(lo) + ".." + format_number(hi)
                            : std::isfinite(lo) ? "NUMBER >= " + format_number(lo)
                                                : "";
  return CLI::Validator(check, range);
}

CLI::Validator one_of(const std::vector<std::string>& names) {
  std::string listed;
  for (const std::string& name : names) listed += (listed.empty() ? "" : ", ") + name;
  auto check = [names, listed](const std::string& text) -> std::string {
    for (const std::string& name : names)
      if (text == name) return "";
    return "'" + text + "' is not one of " + listed;
  };
  return CLI::Validator(check, "{" + listed + "}");
}

CLI::Validator accepted_by(std::function<bool(const std::string&)> accepts, const std::string& rule) {
  auto check = [accepts, rule](const std::string& text) -> std::string {
    return accepts(text) ? "" : "'" + text + "' is not " + rule;
  };
  return CLI::Validator(check, "");
}

CLI::Validator checked_by(std::function<std::string(const std::string&)> check) {
  return CLI::Validator([check](const std::string& text) { return check(text); }, "");
}

CLI::Validator number_checked_by(std::function<std::string(double)> check, const std::string& description) {
  auto read_and_check = [check](std::string& text) -> std::string {
    double value = 0;
    if (const std::string error = read_number(text, value); !error.empty()) return error;
    if (const std::string error = check(value); !error.empty()) return error;
    if (std::isfinite(value)) text = exact_text(value);  // as number() does
    return "";
  };
  return CLI::Validator(read_and_check, description);
}

CLI::Validator output_path() {
  auto check = [](const std::string& text) -> std::string {
    return text.empty() ? "must not be empty (- is standard output)" : "";
  };
  return CLI::Validator(check, "");
}

CLI::Validator canvas_size(int lo, int hi) {
  const CLI::Validator side = whole_number(lo, hi);
  const std::string rule = "each side from " + std::to_string(lo) + " to " + std::to_string(hi);
  auto check = [side](std::string& text) -> std::string {
    const std::size_t x = text.find_first_of("xX");
    if (x == std::string::npos) return "'" + text + "' is not WxH (e.g. 1200x900)";
    std::string w = text.substr(0, x), h = text.substr(x + 1);
    for (std::string* part : {&w, &h})
      if (const std::string error = side(*part); !error.empty()) return "'" + text + "': a side " + error;
    text = w + "x" + h;
    return "";
  };
  return CLI::Validator(check, "WxH, " + rule);
}

CLI::Validator figure_path() {
  auto check = [](const std::string& text) -> std::string {
    if (!figure_format(text)) return "'" + text + "' does not end in .svg, .png or .pdf";
    if (!figures_available())
      return "this fcregions was built without figures (FCREGIONS_FIGURES=OFF; they need cairo)";
    return "";
  };
  return CLI::Validator(check, "");
}

std::vector<std::string> method_names(bool with_all) {
  std::vector<std::string> names;
  for (Method m : kAllMethods) names.push_back(to_string(m));
  if (with_all) names.push_back("all");
  return names;
}

}  // namespace fcregions::cli
