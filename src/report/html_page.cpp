#include "report/html_page.hpp"

#include "report/svg_writer.hpp"

namespace fcregions::report {

std::string html_page(const std::string& title, const std::string& body, const std::string& script) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         // Nothing from the network: no script, style, font or image but those inline.
         "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
         "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:\">\n<title>" +
         escape_xml(title) + "</title>\n<style>\n" + report_style() + "</style>\n</head>\n<body>\n" + body +
         "<script>\n" + script + "</script>\n</body>\n</html>\n";
}

std::string json_script(const std::string& id, const std::string& json_text) {
  std::string out = "<script type=\"application/json\" id=\"" + id + "\">";
  out.reserve(out.size() + json_text.size() + 16);
  for (char c : json_text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out + "</script>\n";
}

}  // namespace fcregions::report
