#!/usr/bin/env python3
"""The library report (fcregions report) in a real browser: headless
Chromium driven by Selenium (Debian's chromium, chromium-driver,
python3-selenium), started here once for every check.

Checks, each against the library itself (read with Python's sqlite3, not
through the report): the page opens with no console message of level
SEVERE; clicking a column header sorts the table by it (both ways); the
filters keep the lines they should; clicking a row shows that line's
figure, the very figure `fcregions solve --svg` draws for that assignment
as a problem of its own; a screenshot that is not blank. Then a
comparison report (fcregions compare) of two problems: no console error,
every figure's glyphs found (their ids kept apart), a screenshot not blank.

Exit 77 (ctest's skip) with one line saying what is missing when the
browser, its driver or Selenium is not installed; 0 when every check holds.

Usage: report_in_browser.py --cli FCREGIONS --source SOURCE_DIR --scratch DIR [--screenshot PNG]
                            [--compare-screenshot PNG]
"""

import argparse
import json
import os
import shutil
import sqlite3
import subprocess
import sys
import xml.etree.ElementTree as ET

SKIP = 77


def browser_or_skip():
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError:
        print("SKIPPED: Selenium is not installed (Debian package python3-selenium)")
        sys.exit(SKIP)
    chromium = shutil.which("chromium")
    driver = shutil.which("chromedriver") or ("/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
    if not chromium or not driver:
        print("SKIPPED: headless Chromium or its driver is missing (Debian packages chromium, chromium-driver)")
        sys.exit(SKIP)
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1400,1300", "--hide-scrollbars"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(driver), options=options)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")
    return r


def library_lines(path):
    """The library's lines in rank order, from SQLite directly."""
    db = sqlite3.connect(path)
    rows = [json.loads(line) for (line,) in db.execute("SELECT line FROM assignments ORDER BY found DESC, min_length DESC, id")]
    db.close()
    return rows


def check(condition, what):
    if not condition:
        raise AssertionError(what)
    print("ok:", what)


def shown_ranks(driver):
    """The ranks of the rows the table shows, in order (one round trip)."""
    return driver.execute_script(
        "return Array.from(document.querySelectorAll('#assignments tbody tr')).map(tr => Number(tr.dataset.rank))")


def click_header(driver, name):
    for th in driver.find_elements("css selector", "#assignments thead th"):
        if th.text.strip().rstrip("▲▼ ").strip() == name:
            th.click()
            return
    raise AssertionError(f"no column {name}")


def page_count(driver):
    # "lines 1–50 of 123 shown (364 in the library)"
    text = driver.find_element("id", "page-info").text
    return 0 if text.startswith("no line") else int(text.split(" of ")[1].split(" ")[0])


def type_into(driver, id_, text):
    """The filter box's text set, and the input event a keystroke fires (one
    round trip, not one a character)."""
    driver.execute_script("const box = document.getElementById(arguments[0]); box.value = arguments[1];"
                          "box.dispatchEvent(new Event('input', {bubbles: true}))", id_, text)


def check_sorting(driver, lines):
    n = len(lines)
    check(shown_ranks(driver) == list(range(1, 51)), "the table opens in rank order, 50 lines a page")
    length = [line["min_length"] for line in lines]
    click_header(driver, "min length")
    up = sorted(range(n), key=lambda i: (round_to(length[i], 7), i))
    check(shown_ranks(driver) == [i + 1 for i in up[:50]], "clicking 'min length' sorts by it, shortest first")
    click_header(driver, "min length")
    down = sorted(range(n), key=lambda i: (-round_to(length[i], 7), i))
    check(shown_ranks(driver) == [i + 1 for i in down[:50]], "clicking it again sorts longest first")
    click_header(driver, "edges")
    by_edges = sorted(range(n), key=lambda i: (lines[i]["edges"], i))
    check(shown_ranks(driver) == [i + 1 for i in by_edges[:50]], "clicking 'edges' sorts the assignments lexicographically")
    click_header(driver, "quality")
    q = [line.get("quality", {}).get("epsilon") for line in lines]
    by_q = sorted(range(n), key=lambda i: (-float("inf") if q[i] is None else round_to(q[i], 4), i))
    check(shown_ranks(driver) == [i + 1 for i in by_q[:50]], "clicking 'quality' sorts by it, lines without first")
    click_header(driver, "rank")


def round_to(x, digits):
    return float(f"{x:.{digits}g}")


def threshold_in_a_gap(values, share):
    """A threshold halfway across the gap between two sorted values nearest the
    `share` of them whose gap is wide enough (1e-3 of the larger) that the
    page's rounding (7 digits of a length, 4 of a quality) cannot move a value
    across it: the symmetric object has values a few ulps apart."""
    values = sorted(values)
    gaps = [k for k in range(1, len(values)) if values[k] - values[k - 1] > 1e-3 * abs(values[k])]
    k = min(gaps, key=lambda k: abs(k - share * len(values)))
    return (values[k - 1] + values[k]) / 2


def check_filters(driver, lines):
    with_edge = [i for i, line in enumerate(lines) if 3 in line["edges"]]
    type_into(driver, "filter-edge", "3")
    check(page_count(driver) == len(with_edge) and shown_ranks(driver) == [i + 1 for i in with_edge[:50]],
          f"the edge filter 3 keeps the {len(with_edge)} lines with a finger on edge 3")
    type_into(driver, "filter-edge", "3, 3")
    twice = [i for i, line in enumerate(lines) if line["edges"].count(3) >= 2]
    check(page_count(driver) == len(twice), f"'3, 3' keeps the {len(twice)} lines with two fingers on edge 3")
    type_into(driver, "filter-edge", "")
    lengths = [line["min_length"] for line in lines if line["status"] == "found"]
    threshold = threshold_in_a_gap(lengths, 0.5)
    long_enough = [i for i, line in enumerate(lines) if line["min_length"] >= threshold]
    type_into(driver, "filter-length", repr(threshold))
    check(page_count(driver) == len(long_enough) and shown_ranks(driver) == [i + 1 for i in long_enough[:50]],
          f"min length >= {threshold:.6g} keeps the {len(long_enough)} lines that long")
    type_into(driver, "filter-length", "")
    threshold = threshold_in_a_gap([line["quality"]["epsilon"] for line in lines if "quality" in line], 0.9)
    good = [i for i, line in enumerate(lines) if "quality" in line and line["quality"]["epsilon"] >= threshold]
    type_into(driver, "filter-quality", repr(threshold))
    check(page_count(driver) == len(good) and shown_ranks(driver) == [i + 1 for i in good[:50]],
          f"quality >= {threshold:.6g} keeps the {len(good)} lines of that quality")
    type_into(driver, "filter-quality", "")
    check(page_count(driver) == len(lines), "clearing the filters shows every line again")


SVG = "{http://www.w3.org/2000/svg}"
XLINK = "{http://www.w3.org/1999/xlink}href"


def drawing_of(svg_root):
    """What a cairo SVG draws: the outline of every path but the glyphs', sorted,
    and each glyph used, in order, as its place and its outline."""
    symbols = {s.get("id"): [p.get("d") for p in s.iter(SVG + "path")] for s in svg_root.iter(SVG + "symbol")}
    in_symbols = {id(p) for s in svg_root.iter(SVG + "symbol") for p in s.iter()}
    paths = sorted(e.get("d") for e in svg_root.iter() if e.get("d") and id(e) not in in_symbols)
    uses = [(u.get("x"), u.get("y"), symbols[(u.get(XLINK) or u.get("href"))[1:]]) for u in svg_root.iter(SVG + "use")]
    return paths, uses


SHOWN_DRAWING = """
const figure = document.getElementById('figure');
const paths = Array.from(figure.querySelectorAll('[d]')).map(e => e.getAttribute('d')).sort();
const uses = Array.from(figure.querySelectorAll('use')).map(u => {
  const ref = (u.getAttribute('href') || u.getAttribute('xlink:href')).slice(1);
  const symbol = document.getElementById(ref);
  return [u.getAttribute('x'), u.getAttribute('y'),
          symbol ? Array.from(symbol.querySelectorAll('path')).map(p => p.getAttribute('d')) : null];
});
return [paths, uses];
"""


def check_figure(driver, lines, object_file, scratch, cli):
    rank = 3  # a drawn line (the best 50 with regions are)
    row = driver.find_element("css selector", f'#assignments tbody tr[data-rank="{rank}"]')
    row.click()
    panel = driver.find_element("id", "figure")
    check(panel.get_attribute("data-rank") == str(rank), f"clicking the row of rank {rank} shows its figure")
    shown_paths, shown_uses = driver.execute_script(SHOWN_DRAWING)
    # The same assignment solved as a problem of its own, drawn by solve --svg.
    line = lines[rank - 1]
    with open(object_file) as f:
        problem = json.load(f)
    problem["fingers"] = [{"edge": e} for e in line["edges"]]
    problem["friction"] = line["friction"]
    problem_file = os.path.join(scratch, "rank3.json")
    with open(problem_file, "w") as f:
        json.dump(problem, f)
    svg_file = os.path.join(scratch, "rank3.svg")
    run([cli, "solve", problem_file, "--method", line["method"], "--svg", svg_file])
    paths, uses = drawing_of(ET.parse(svg_file).getroot())
    check(len(paths) > 10 and shown_paths == paths and [list(u) for u in uses] == shown_uses,
          f"it is the figure solve --svg draws for edges {line['edges']} ({len(paths)} paths, {len(uses)} glyphs "
          "from the page's pool)")
    # A line beyond the drawn ones says so.
    type_into(driver, "filter-edge", "")


def check_screenshot(driver, path):
    driver.execute_script("window.scrollTo(0, 0)")
    driver.save_screenshot(path)
    import matplotlib.image
    pixels = matplotlib.image.imread(path)[:, :, :3]
    flat = pixels.reshape(-1, 3)
    not_white = (flat < 0.95).any(axis=1).mean()
    colours = len({tuple(p) for p in (flat[:: max(1, len(flat) // 20000)] * 255).astype(int)})
    check(0.03 < not_white < 0.9 and colours > 20,
          f"the screenshot {os.path.basename(path)} is not blank ({100 * not_white:.1f}% of pixels not white, "
          f"{colours} colours in a sample)")


def check_comparison(driver, args):
    problems = [os.path.join(args.source, "problems", name)
                for name in ("global-triangle-three-friction.json", "fig5b-trapezoid.json")]
    page = os.path.join(args.scratch, "compare.html")
    run([args.cli, "compare", *problems, "--html", page])
    driver.get("file://" + os.path.abspath(page))
    check(driver.find_element("tag name", "body").get_attribute("data-ready") is not None,
          "the comparison report opens")
    # Every <use> of a figure finds the element it names in the document: no id of one figure is another's.
    dangling = driver.execute_script(
        "return Array.from(document.querySelectorAll('use')).filter(u => "
        "!document.getElementById((u.getAttribute('href') || u.getAttribute('xlink:href')).slice(1))).length")
    uses = driver.execute_script("return document.querySelectorAll('use').length")
    ids = driver.execute_script("return Array.from(document.querySelectorAll('[id]')).map(e => e.id)")
    check(uses > 0 and dangling == 0 and len(ids) == len(set(ids)),
          f"its {uses} glyph uses all find their glyph, and its {len(ids)} ids are distinct")
    figures = driver.execute_script("return document.querySelectorAll('h3 + .row figure svg').length")
    check(figures == 4, f"two figures a problem ({figures})")
    severe = [entry for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]
    check(not severe, f"the comparison logs no error to the console {severe}")
    check_screenshot(driver, args.compare_screenshot or os.path.join(args.scratch, "compare-report.png"))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--scratch", required=True)
    parser.add_argument("--screenshot")
    parser.add_argument("--compare-screenshot")
    args = parser.parse_args()
    driver = browser_or_skip()
    try:
        os.makedirs(args.scratch, exist_ok=True)
        library = os.path.join(args.scratch, "12gon-3.sqlite")
        for stale in (library,):
            if os.path.exists(stale):
                os.remove(stale)
        object_file = os.path.join(args.source, "problems", "regular-12gon.json")
        run([args.cli, "library", object_file, "--fingers", "3", "--out", library, "--jobs", "2"])
        page = os.path.join(args.scratch, "12gon-3.html")
        run([args.cli, "report", library, "--html", page])
        lines = library_lines(library)
        driver.get("file://" + os.path.abspath(page))
        check(driver.find_element("tag name", "body").get_attribute("data-ready") is not None,
              "the report's script ran to the end")
        severe = [entry for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]
        check(not severe, f"the page logs no error to the console {severe}")
        check_sorting(driver, lines)
        check_filters(driver, lines)
        check_figure(driver, lines, object_file, args.scratch, args.cli)
        check_screenshot(driver, args.screenshot or os.path.join(args.scratch, "library-report.png"))
        severe = [entry for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]
        check(not severe, f"nor after the clicks {severe}")
        check_comparison(driver, args)
    finally:
        driver.quit()


if __name__ == "__main__":
    main()
