#include "figure_args.hpp"

#include <algorithm>
#include <cstdio>

#include "base/number_text.hpp"
#include "fcregions/error.hpp"

namespace fcregions::cli {

FigureOptions figure_options(const FigureArgs& args, const std::string& path, const FigureOptions& defaults) {
  FigureOptions options = defaults;
  if (!args.size.empty() && std::sscanf(args.size.c_str(), "%dx%d", &options.width, &options.height) != 2)
    throw std::logic_error("--size '" + args.size + "' passed the parser unread");
  options.dpi = args.dpi;
  const int side = png_pixels(std::max(options.width, options.height), options.dpi);
  if (figure_format(path) == FigureFormat::png && side > kMaxPngSide)
    throw InputError("--dpi", format_number(options.dpi) + " makes a PNG " + std::to_string(side) +
                                  " pixels a side at --size " + std::to_string(options.width) + "x" +
                                  std::to_string(options.height) + "; at most " + std::to_string(kMaxPngSide));
  return options;
}

}  // namespace fcregions::cli
