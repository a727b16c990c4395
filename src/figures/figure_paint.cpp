#include "figures/figure_paint.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cmath>
#include <memory>
#include <sstream>

#include "fcregions/error.hpp"
#include "fcregions/figure.hpp"

namespace fcregions::figure {

double round_down_nicely(double x) {
  const double decade = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0})
    if (m * decade <= x) return m * decade;
  return decade;
}

std::vector<std::string> wrap(const Painter& p, const std::string& s, double size, double width) {
  std::vector<std::string> lines;
  std::istringstream words(s);
  std::string word, line;
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && p.text_width(longer, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

namespace {

void check(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw OutputError(path + ": cannot be written (" + cairo_status_to_string(status) + ")");
}

}  // namespace

void paint_to_file(const std::string& path, int width, int height, double dpi,
                   const std::function<void(cairo_t*)>& draw) {
  using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
  using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;
  const std::optional<FigureFormat> format = figure_format(path);
  if (!format) throw InputError("path", path + " does not end in .svg, .png or .pdf");
  Surface surface(*format == FigureFormat::svg   ? cairo_svg_surface_create(path.c_str(), width, height)
                  : *format == FigureFormat::pdf ? cairo_pdf_surface_create(path.c_str(), width, height)
                                                 : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, png_pixels(width, dpi),
                                                                              png_pixels(height, dpi)),
                  cairo_surface_destroy);
  check(cairo_surface_status(surface.get()), path);
  if (*format == FigureFormat::svg) cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  {
    Context cr(cairo_create(surface.get()), cairo_destroy);
    if (*format == FigureFormat::png)
      cairo_scale(cr.get(), double(png_pixels(width, dpi)) / width, double(png_pixels(height, dpi)) / height);
    draw(cr.get());
    check(cairo_status(cr.get()), path);
  }
  if (*format == FigureFormat::png) check(cairo_surface_write_to_png(surface.get(), path.c_str()), path);
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), path);
}

std::string paint_to_svg(int width, int height, const std::function<void(cairo_t*)>& draw) {
  using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
  using Context = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;
  std::string svg;
  auto append = [](void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  };
  Surface surface(cairo_svg_surface_create_for_stream(append, &svg, width, height), cairo_surface_destroy);
  check(cairo_surface_status(surface.get()), "an SVG figure");
  cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  {
    Context cr(cairo_create(surface.get()), cairo_destroy);
    draw(cr.get());
    check(cairo_status(cr.get()), "an SVG figure");
  }
  cairo_surface_finish(surface.get());
  check(cairo_surface_status(surface.get()), "an SVG figure");
  return svg;
}

}  // namespace fcregions::figure
