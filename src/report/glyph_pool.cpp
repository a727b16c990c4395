#include "report/glyph_pool.hpp"

#include <vector>

namespace fcregions::report {
namespace {

// The value of attribute `name` in the tag text `tag` ("" when absent).
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos) return "";
  const std::size_t from = at + key.size();
  return tag.substr(from, tag.find('"', from) - from);
}

}  // namespace

std::string GlyphPool::take(const std::string& svg) {
  std::map<std::string, std::string> renamed;  // the figure's glyph id: the pool's
  std::string out;
  out.reserve(svg.size());
  std::size_t at = 0;
  for (std::size_t open; (open = svg.find("<symbol", at)) != std::string::npos;) {
    const std::size_t body = svg.find('>', open) + 1, close = svg.find("</symbol>", body);
    if (body == 0 || close == std::string::npos) break;
    out.append(svg, at, open - at);
    const std::string id = attribute(svg.substr(open, body - open), "id");
    const std::string content = svg.substr(body, close - body);
    auto [it, added] = id_of_.emplace(content, "fcg" + std::to_string(id_of_.size()));
    if (added) symbols_ += "<symbol overflow=\"visible\" id=\"" + it->second + "\">" + content + "</symbol>\n";
    renamed[id] = it->second;
    at = close + std::string("</symbol>").size();
    if (svg.compare(at, 1, "\n") == 0) ++at;
  }
  out.append(svg, at, std::string::npos);
  // Each reference to a pooled glyph: href="#ID" (xlink:href too).
  std::string done;
  done.reserve(out.size());
  at = 0;
  for (std::size_t ref; (ref = out.find("href=\"#", at)) != std::string::npos;) {
    const std::size_t from = ref + 7, end = out.find('"', from);
    const auto it = renamed.find(out.substr(from, end - from));
    done.append(out, at, from - at);
    done += it == renamed.end() ? out.substr(from, end - from) : it->second;
    at = end;
  }
  return done.append(out, at, std::string::npos);
}

std::string GlyphPool::defs() const {
  if (symbols_.empty()) return "";
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"0\" height=\"0\" style=\"position:absolute\" "
         "aria-hidden=\"true\"><defs>\n" +
         symbols_ + "</defs></svg>\n";
}

}  // namespace fcregions::report
