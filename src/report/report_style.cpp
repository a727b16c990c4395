// The report pages' style sheet (html_page.hpp): system fonts only.
#include "report/html_page.hpp"

namespace fcregions::report {

const char* report_style() {
  return R"css(
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1400px; padding: 0 1em; color: #222; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
h2 { font-size: 1.15em; margin-top: 1.6em; border-bottom: 1px solid #ddd; }
figure { margin: 0; }
figcaption { font-size: 0.85em; color: #555; max-width: 560px; }
.row { display: flex; flex-wrap: wrap; gap: 1.5em; align-items: flex-start; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { padding: 0.2em 0.6em; text-align: left; border-bottom: 1px solid #eee; }
td.n, th.n { text-align: right; font-variant-numeric: tabular-nums; }
table.summary th { font-weight: 600; color: #444; }
#assignments th { cursor: pointer; user-select: none; background: #f4f4f4; position: sticky; top: 0; }
#assignments th[aria-sort="ascending"]::after { content: " \25B2"; }
#assignments th[aria-sort="descending"]::after { content: " \25BC"; }
#assignments tbody tr { cursor: pointer; }
#assignments tbody tr:hover { background: #f0f6ff; }
#assignments tbody tr.selected { background: #dbe9ff; }
#assignments tbody tr.drawn td:first-child { font-weight: 600; }
.filters { display: flex; flex-wrap: wrap; gap: 1em; margin: 0.6em 0; align-items: center; }
.filters input { width: 7em; }
.pager { margin: 0.5em 0; display: flex; gap: 0.6em; align-items: center; }
#figure { width: 420px; }
#assignments td, #assignments th { white-space: nowrap; }
details#record { margin-top: 0.8em; }
#figure svg { width: 100%; height: auto; border: 1px solid #ddd; }
.note { color: #666; font-size: 0.9em; }
.warning { color: #8a4b00; }
.status-f { color: #1a7f37; } .status-n, .status-p { color: #777; } .status-r { color: #b42318; }
pre { background: #f7f7f7; padding: 0.5em; overflow-x: auto; font-size: 0.85em; }
)css";
}

}  // namespace fcregions::report
