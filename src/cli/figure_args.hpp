#pragma once
// The canvas options of the commands that draw a figure (solve --svg,
// tradeoff --svg, report): --size WxH in px and --dpi for a PNG
// (FigureOptions in figure.hpp). Their values are checked by the parser
// (validators.hpp: canvas_size, number); what only the two together and the
// file's format decide, a PNG too large, by figure_options.

#include <optional>
#include <string>

#include "fcregions/figure.hpp"

namespace fcregions::cli {

// A canvas side, in px: room for the legend column and the object, and
// few enough pixels to hold in memory.
inline constexpr int kMinFigureSide = 240;
inline constexpr int kMaxFigureSide = 8000;
inline constexpr double kMinDpi = 24, kMaxDpi = 1200;
// A PNG's side at most this many pixels (cairo's image surfaces take up to
// 32767; 16000 x 16000 is a GB of pixels already).
inline constexpr int kMaxPngSide = 16000;

struct FigureArgs {
  std::string size;  // "WxH" as canvas_size made it; empty: the command's default
  double dpi = kReferenceDpi;
};

// The options `args` asks for over `defaults`; for a .png `path`, throws
// InputError naming --dpi when a side would pass kMaxPngSide pixels.
FigureOptions figure_options(const FigureArgs& args, const std::string& path, const FigureOptions& defaults);

}  // namespace fcregions::cli
