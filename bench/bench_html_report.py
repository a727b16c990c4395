#!/usr/bin/env python3
"""The HTML library report at 10^5 lines (docs/formats.md, "Library
reports"): the size of the page `fcregions report` writes, the time it takes
to write it, and in headless Chromium (Selenium, as tests/browser/) the time
from navigation to the end of the page's script (time to interactive: the
table rendered, its handlers bound), and the time a sort and a filter take.

The library: the star 40-gon of bench/make_star_object.py, every assignment
of 4 fingers (123 410 lines), global, --jobs 2 (about 10 s on 2 cores).
Prints the "HTML report" section of bench/RESULTS.md (markdown) on stdout.

Usage: bench/bench_html_report.py CLI [--repeats R] [--keep DIR]
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "browser"))
from report_in_browser import browser_or_skip, click_header, page_count, type_into  # noqa: E402


def timed(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--keep")
    args = parser.parse_args()
    cli = os.path.abspath(args.cli)
    work = args.keep or tempfile.mkdtemp(prefix="fcregions-bench-html.")
    os.makedirs(work, exist_ok=True)
    star = os.path.join(work, "star40.json")
    library = os.path.join(work, "star40-4.sqlite")
    page = os.path.join(work, "star40-4.html")
    subprocess.run([sys.executable, os.path.join(HERE, "make_star_object.py"), "40", star], check=True)
    if not os.path.exists(library):
        subprocess.run([cli, "library", star, "--fingers", "4", "--jobs", "2", "--out", library], check=True,
                       capture_output=True)
    writes = [timed([cli, "report", library, "--html", page]) for _ in range(args.repeats)]
    size = os.path.getsize(page)
    driver = browser_or_skip()
    ready, loads, sorts, filters, read = [], [], [], [], []
    try:
        for _ in range(args.repeats):
            start = time.perf_counter()
            driver.get("file://" + page)
            loads.append(time.perf_counter() - start)
            ready.append(float(driver.find_element("tag name", "body").get_attribute("data-ready")) / 1000)
            read.append(driver.execute_script("return performance.getEntriesByType('navigation')[0].responseEnd") / 1000)
            lines = page_count(driver)
            start = time.perf_counter()
            click_header(driver, "min length")
            driver.find_element("css selector", "#assignments tbody tr")
            sorts.append(time.perf_counter() - start)
            start = time.perf_counter()
            type_into(driver, "filter-edge", "7")
            kept = page_count(driver)
            filters.append(time.perf_counter() - start)
        severe = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
    finally:
        driver.quit()
    load = os.getloadavg()
    med = statistics.median
    print("## HTML report\n")
    print(f"`bench/bench_html_report.py build/fcregions --repeats {args.repeats}`: the library of the star 40-gon "
          f"(`bench/make_star_object.py 40`), 4 fingers, global, SQLite: {lines} lines. Machine: `nproc` "
          f"{os.cpu_count()}, load average {load[0]:.1f} at the end; medians of {args.repeats}.\n")
    print("| what | median | runs | target |")
    print("|---|---:|---|---|")
    print(f"| page size | {size / 1e6:.2f} MB | | < 10 MB |")
    print(f"| `fcregions report` (read, draw 50 figures, write) | {med(writes):.2f} s | "
          f"{', '.join(f'{t:.2f}' for t in writes)} | |")
    print(f"| time to interactive (navigation to the script's end, `performance.now()`) | {med(ready):.2f} s | "
          f"{', '.join(f'{t:.2f}' for t in ready)} | < 2 s |")
    print(f"| of which the file's read (navigation to `responseEnd`) | {med(read):.2f} s | "
          f"{', '.join(f'{t:.2f}' for t in read)} | |")
    print(f"| `driver.get` (until the load event) | {med(loads):.2f} s | {', '.join(f'{t:.2f}' for t in loads)} | |")
    print(f"| sort by min length (click to rendered) | {med(sorts):.3f} s | {', '.join(f'{t:.3f}' for t in sorts)} | |")
    print(f"| filter edge 7 ({kept} lines kept) | {med(filters):.3f} s | {', '.join(f'{t:.3f}' for t in filters)} | |")
    print(f"\nConsole errors: {len(severe)}.")


if __name__ == "__main__":
    main()
