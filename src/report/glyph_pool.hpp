#pragma once
// One copy of each glyph for every figure of a page. Cairo's SVG draws text
// as glyph outlines, each a <symbol> of the figure's own, some 70 kB a
// figure and the same in every figure; a pool keeps each distinct outline
// once, in a hidden <svg> of the page (ids belong to the document, so a
// figure's <use> finds it there), and each figure refers to it.

#include <map>
#include <string>

namespace fcregions::report {

class GlyphPool {
 public:
  // `svg` without its glyph <symbol>s, each <use> of one pointed at the
  // pool's copy (ids fcg0, fcg1, ...), which is added when new.
  std::string take(const std::string& svg);
  // The hidden <svg> of every glyph taken (empty when none was).
  std::string defs() const;

 private:
  std::map<std::string, std::string> id_of_;  // a symbol's content: its id in the pool
  std::string symbols_;
};

}  // namespace fcregions::report
