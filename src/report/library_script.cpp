// The library report's script (library_report.hpp): the table of
// assignments from the page's JSON blob (library_blob), sorted by the
// column whose header is clicked, filtered by edge, min length and quality,
// shown a page at a time; a row's figure shown when the row is clicked.
#include "report/library_report.hpp"

namespace fcregions::report {

const char* library_script() {
  return R"js(
"use strict";
(function () {
  const D = JSON.parse(document.getElementById("data").textContent);
  // Figure j's SVG, parsed from its own script element when first shown.
  const figure = (j) => JSON.parse(document.getElementById("figure-" + j).textContent);
  const n = D.status.length, N = D.fingers, PAGE = 50;
  const STATUS = { f: "found", n: "none", p: "none (pruned)", r: "refused" };
  // Where each line's regions start in D.regions (-1: none).
  const regionsAt = new Int32Array(n);
  for (let i = 0, k = 0; i < n; ++i) regionsAt[i] = D.status[i] === "f" ? 2 * N * k++ : -1;
  const figureOf = new Map();
  D.figures.forEach((rank, j) => figureOf.set(rank, j));
  const num = (x) => (x === null ? -Infinity : x);  // no quality sorts below every quality
  function lexicographic(a, b, at, values, width) {
    const i = at(a), j = at(b);
    if (i < 0 || j < 0) return (j < 0) - (i < 0);  // lines without sort below lines with
    for (let k = 0; k < width; ++k) if (values[i + k] !== values[j + k]) return values[i + k] - values[j + k];
    return 0;
  }
  const regionsText = (i) => {
    const at = regionsAt[i];
    if (at < 0) return "";
    let s = [];
    for (let k = 0; k < N; ++k)
      s.push("e" + D.edges[N * i + k] + " [" + D.regions[at + 2 * k] + ", " + D.regions[at + 2 * k + 1] + "]");
    return s.join("  ");
  };
  const columns = [
    { name: "rank", cmp: (a, b) => a - b, cell: (i) => i + 1, n: true },
    { name: "edges", cmp: (a, b) => lexicographic(a, b, (i) => N * i, D.edges, N),
      cell: (i) => "[" + D.edges.slice(N * i, N * i + N).join(", ") + "]" },
    { name: "status", cmp: (a, b) => (D.status[a] < D.status[b] ? -1 : D.status[a] > D.status[b] ? 1 : 0),
      cell: (i) => STATUS[D.status[i]] },
    { name: "min length", cmp: (a, b) => D.length[a] - D.length[b], cell: (i) => D.length[i], n: true },
    { name: "quality", cmp: (a, b) => num(D.quality[a]) - num(D.quality[b]),
      cell: (i) => (D.quality[i] === null ? "–" : D.quality[i]), n: true },
    { name: "µs", cmp: (a, b) => D.us[a] - D.us[b], cell: (i) => D.us[i], n: true },
    { name: "regions", cmp: (a, b) => lexicographic(a, b, (i) => regionsAt[i], D.regions, 2 * N),
      cell: regionsText },
  ];
  const table = document.getElementById("assignments");
  const head = table.querySelector("thead tr"), body = table.querySelector("tbody");
  const state = { column: 0, direction: 1, page: 0, rows: null, selected: -1 };

  columns.forEach((c, k) => {
    const th = document.createElement("th");
    th.textContent = c.name;
    if (c.n) th.className = "n";
    th.dataset.column = String(k);
    th.addEventListener("click", () => sortBy(k));
    head.appendChild(th);
  });

  function edgeFilter() {
    const text = document.getElementById("filter-edge").value.trim();
    if (!text) return null;
    const need = new Map();
    for (const word of text.split(/[\s,]+/)) {
      const e = Number(word);
      if (!Number.isInteger(e) || e < 0) return "bad";
      need.set(e, (need.get(e) || 0) + 1);
    }
    return need;
  }
  function numberFilter(id) {
    const text = document.getElementById(id).value.trim();
    if (!text) return null;
    const x = Number(text);
    return Number.isFinite(x) ? x : "bad";
  }
  // The lines the filters keep, in rank order.
  function filtered() {
    const need = edgeFilter(), minLength = numberFilter("filter-length"), minQuality = numberFilter("filter-quality");
    const bad = [need, minLength, minQuality].includes("bad");
    document.getElementById("filter-error").textContent = bad ? "not a number (edges: whole numbers, e.g. 3, 5)" : "";
    const kept = new Int32Array(n);
    let m = 0;
    for (let i = 0; i < n; ++i) {
      if (bad) break;
      if (minLength !== null && !(D.length[i] >= minLength)) continue;
      if (minQuality !== null && !(D.quality[i] !== null && D.quality[i] >= minQuality)) continue;
      if (need) {
        let ok = true;
        for (const [e, count] of need) {
          let c = 0;
          for (let k = 0; k < N; ++k) c += D.edges[N * i + k] === e;
          if (c < count) { ok = false; break; }
        }
        if (!ok) continue;
      }
      kept[m++] = i;
    }
    return kept.subarray(0, m);
  }
  function order() {
    const c = columns[state.column], d = state.direction;
    if (state.column === 0 && d > 0) return;  // the filters keep rank order
    state.rows.sort((a, b) => d * c.cmp(a, b) || a - b);  // ties in rank order
  }
  function sortBy(k) {
    state.direction = state.column === k ? -state.direction : 1;
    state.column = k;
    order();
    state.page = 0;
    render();
  }
  function refilter() {
    state.rows = filtered();
    order();
    state.page = 0;
    render();
  }
  function render() {
    const rows = state.rows, pages = Math.max(1, Math.ceil(rows.length / PAGE));
    state.page = Math.min(state.page, pages - 1);
    const from = state.page * PAGE, to = Math.min(rows.length, from + PAGE);
    let html = "";
    for (let r = from; r < to; ++r) {
      const i = rows[r];
      const cls = (figureOf.has(i) ? "drawn" : "") + (i === state.selected ? " selected" : "");
      html += '<tr data-rank="' + (i + 1) + '" class="' + cls + '">';
      columns.forEach((c, k) => {
        const extra = k === 2 ? ' class="status-' + D.status[i] + '"' : c.n ? ' class="n"' : "";
        html += "<td" + extra + ">" + c.cell(i) + "</td>";
      });
      html += "</tr>";
    }
    body.innerHTML = html;
    head.querySelectorAll("th").forEach((th, k) =>
      th.setAttribute("aria-sort", k === state.column ? (state.direction > 0 ? "ascending" : "descending") : "none"));
    document.getElementById("page-info").textContent = rows.length
      ? "lines " + (from + 1) + "–" + to + " of " + rows.length + " shown (" + n + " in the library)"
      : "no line matches (" + n + " in the library)";
    document.getElementById("page-prev").disabled = state.page === 0;
    document.getElementById("page-next").disabled = state.page >= pages - 1;
  }
  function select(i) {
    state.selected = i;
    const panel = document.getElementById("figure"), title = document.getElementById("figure-title");
    title.textContent = "rank " + (i + 1) + ": edges [" + D.edges.slice(N * i, N * i + N).join(", ") + "], " +
      STATUS[D.status[i]] + (D.status[i] === "f" ? ", min length " + D.length[i] : "");
    if (figureOf.has(i)) {
      panel.innerHTML = figure(figureOf.get(i));
      panel.dataset.rank = String(i + 1);
    } else {
      panel.innerHTML = '<p class="note">' + (D.status[i] === "f"
        ? "Only the " + D.figures.length + " best lines with regions are drawn (fcregions report --top K)."
        : "This line has no regions to draw.") + "</p>";
      panel.dataset.rank = "";
    }
    render();
  }
  body.addEventListener("click", (event) => {
    const tr = event.target.closest("tr");
    if (tr) select(Number(tr.dataset.rank) - 1);
  });
  document.getElementById("page-prev").addEventListener("click", () => { --state.page; render(); });
  document.getElementById("page-next").addEventListener("click", () => { ++state.page; render(); });
  for (const id of ["filter-edge", "filter-length", "filter-quality"])
    document.getElementById(id).addEventListener("input", refilter);
  refilter();
  if (D.figures.length) select(D.figures[0]);
  document.body.dataset.ready = String(performance.now());
})();
)js";
}

}  // namespace fcregions::report
