#pragma once
// The frame of the report's HTML pages: one self-contained file (its style,
// script and data inline, nothing fetched), and JSON embedded in it.

#include <string>

namespace fcregions::report {

// A whole HTML document: `title` (escaped), the report's style sheet, the
// `body` as written, then `script` in a <script> element at the end.
std::string html_page(const std::string& title, const std::string& body, const std::string& script);

// JSON text as the content of <script type="application/json" id="ID">:
// every '<' written \u003c, so that no "</script>" or "<!--" inside a
// string ends or changes the element (the JSON it parses to is the same).
std::string json_script(const std::string& id, const std::string& json_text);

// The report's style sheet (report_style.cpp).
const char* report_style();

}  // namespace fcregions::report
