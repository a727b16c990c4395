#!/usr/bin/python3
"""The benchmark report: reads the JSON that bench_report.sh's run left in
RUNS (one file per bench program, plus machine.txt, load.txt and
programs.txt), writes RESULTS (markdown) and prints the README's table.

    /usr/bin/python3 bench/bench_report.py RUNS RESULTS.md
    /usr/bin/python3 bench/bench_report.py --threshold RUNS RESULTS.md
        (only the section "q > 0 against q = 0 (issue 31)", from a run of
        bench_quality's threshold benchmarks: bench/bench_threshold.sh)

Every time is the median over the repetitions of a benchmark. Methods
(global, lp, the paper's) are timed by the `seconds` each result reports
(wall clock: the computation, without the certificates); their CPU time is
that of whole solve() calls, certificates included. Everything else is CPU
time, steadier than wall time on a shared machine, except the library
(wall time: several threads).
"""

import json
import math
import pathlib
import re
import statistics
import sys

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
SUFFIX = re.compile(r"/(real_time|manual_time|repeats:\d+|min_time:[0-9.]+|iterations:\d+)")
INSTANCE = re.compile(r"(?P<what>.+)/(?P<family>[a-z]+(?:-[a-z]+)*-mu[0-9.]+)/N=(?P<n>\d+)")
FAMILIES = {
    "alternate-mu0": "regular 2N-gon, fingers on alternate edges, frictionless",
    "alternate-mu0.1": "regular 2N-gon, fingers on alternate edges, μ = 0.1",
    "alternate-mu0.3": "regular 2N-gon, fingers on alternate edges, μ = 0.3",
    "nearregular-mu0.01": "N-gon with jittered vertex angles (distinct edges), a finger per edge, μ = 0.01",
    "star-mu0.02": "star-shaped non-convex polygon, N/2 edges facing the centre with a finger each, two fingers "
                   "on every other notch edge, min_gap, μ = 0.02",
    "easy-alternate-mu0.1": "128-gon, 64 fingers on alternate edges, μ = 0.1: whole edges independent (not binding)",
}


class Runs:
    """The medians of one run: runs[what][(family, n)] = benchmark dict, plus
    'wall' and 'cpu' in seconds."""

    def __init__(self, directory):
        self.dir = pathlib.Path(directory)
        self.by = {}
        self.other = {}
        for path in sorted(self.dir.glob("bench_*.json")):
            data = json.loads(path.read_text())
            for b in data["benchmarks"]:
                if b.get("error_occurred"):
                    raise SystemExit(f"{path.name}: {b['run_name']}: {b.get('error_message')}")
                if b.get("aggregate_name") != "median":
                    continue
                scale = UNIT[b["time_unit"]]
                entry = dict(b, wall=b["real_time"] * scale, cpu=b["cpu_time"] * scale)
                name = SUFFIX.sub("", b["run_name"])
                m = INSTANCE.fullmatch(name)
                if m:
                    self.by.setdefault(m["what"], {})[(m["family"], int(m["n"]))] = entry
                else:
                    self.other[name] = entry

    def get(self, what, family, n):
        return self.by.get(what, {}).get((family, n))

    def time(self, what, family, n, field):
        e = self.get(what, family, n)
        return e[field] if e else None

    def sizes(self, what, family):
        return sorted(n for f, n in self.by.get(what, {}) if f == family)

    def families(self, what):
        return sorted({f for f, _ in self.by.get(what, {})}, key=list(FAMILIES).index)


def fmt(seconds):
    if seconds is None:
        return "—"
    for unit, scale in (("s", 1), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"


def ratio(a, b):
    return f"{a / b:.3g}" if a is not None and b else "—"


def number(x, digits=4):
    return "—" if x is None else f"{x:.{digits}g}"


def exponent(points):
    """Least-squares slope of log(time) over log(N), from N = 8 on (at N = 4
    fixed costs dominate); None with fewer than two sizes."""
    pts = [(math.log(n), math.log(t)) for n, t in points if n >= 8 and t]
    if len(pts) < 2:
        return None
    k = len(pts)
    sx = sum(x for x, _ in pts)
    sy = sum(y for _, y in pts)
    sxx = sum(x * x for x, _ in pts)
    sxy = sum(x * y for x, y in pts)
    return (k * sxy - sx * sy) / (k * sxx - sx * sx)


def fitted(runs, what, family, field):
    ns = [n for n in runs.sizes(what, family) if n >= 8]
    e = exponent([(n, runs.time(what, family, n, field)) for n in ns])
    return "—" if e is None else f"N^{e:.2f} ({ns[0]}–{ns[-1]})"


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" if i == 0 else "---:" for i in range(len(header))) + "|"]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out) + "\n"


def machine(runs):
    info = {}
    for line in (runs.dir / "machine.txt").read_text().splitlines():
        key, _, value = line.partition(" ")
        info[key] = value
    stamped = [tuple(map(float, line.split())) for line in (runs.dir / "load.txt").read_text().splitlines()
               if len(line.split()) == 2]
    samples = [load for _, load in stamped]
    times = [(name, int(t)) for name, t in (line.split() for line in (runs.dir / "programs.txt").read_text().splitlines())]
    duration = times[-1][1] - times[0][1]
    loads = {}
    for (name, t0), (_, t1) in zip(times, times[1:]):
        during = [load for t, load in stamped if t0 <= t <= t1]
        if during:
            loads[name] = during
    return info, samples, duration, loads


def load_summary(samples):
    return (f"{min(samples):.1f} / {statistics.median(samples):.1f} / {max(samples):.1f}" if samples else "—")


def instances_section(runs):
    rows = []
    for family in runs.families("global"):
        for n in runs.sizes("global", family):
            g = runs.get("global", family, n)
            rows.append([f"`{family}`", n, number(g["min_length"]), number(g["shortest_allowed"]),
                         f"{g['min_length'] / g['shortest_allowed']:.3f}", int(g["sets"]), int(g["pairs_solved"]),
                         int(g["simplex_solves"])])
    text = ("Instances: `problems/bench/<family>-N<N>.json`, written by `bench/make_instances.py` (seeded), which "
            "says what each family is and why force closure binds on it:\n\n")
    text += "".join(f"- `{f}`: {d}\n" for f, d in FAMILIES.items()) + "\n"
    text += ("Every benchmark asserts that its instance binds: global's optimum is below 0.9 × every finger's "
             "allowed interval (the easy instance is the exception, on purpose). Optimum / shortest allowed "
             "interval, and what `global` did (`details.search`):\n\n")
    return text + table(["instance", "N", "optimum", "shortest allowed", "ratio", "dependent sets", "pairs solved",
                         "of which simplex"], rows)


def global_section(runs):
    rows = []
    for family in runs.families("global"):
        if family.startswith("easy"):
            continue
        for n in runs.sizes("global", family):
            g, lp = runs.get("global", family, n), runs.get("lp", family, n)
            rows.append([f"`{family}`", n, fmt(g["wall"]), fmt(g["cpu"]), fmt(lp["wall"]) if lp else "—",
                         ratio(lp["wall"], g["wall"]) if lp else "—", number(g["min_length"]),
                         number(lp["min_length"]) if lp else "—"])
    text = ("`global` against `lp` (solve() as a user calls it; wall = the result's `seconds`, CPU = whole solve() "
            "calls including both certificates; lp where it runs: N = 4…32 and within its limits, "
            "`src/pipeline/size_limits.hpp`):\n\n")
    text += table(["instance", "N", "global (wall)", "global (CPU, with certificates)", "lp (wall)",
                   "lp / global", "global min length", "lp min length"], rows)
    text += "\nFitted scaling (least-squares slope of log time over log N, from N = 8 on):\n\n"
    fit_rows = [[f"`{f}`", fitted(runs, "global", f, "wall"), fitted(runs, "global", f, "cpu"),
                 fitted(runs, "algorithm1", f, "cpu")] for f in runs.families("global") if not f.startswith("easy")]
    return text + table(["family", "global (wall)", "global (CPU)", "Algorithm 1 (CPU)"], fit_rows)


PHASES = ["model", "sets", "bounds", "optimum", "grow"]


def phases_section(runs):
    rows = []
    for family in runs.families("phase_sets"):
        for n in runs.sizes("phase_sets", family):
            t = {p: runs.time("phase_" + p, family, n, "cpu") for p in PHASES}
            total = t["model"] + t["sets"] + t["optimum"] + t["grow"]
            g = runs.get("global", family, n)
            rows.append([f"`{family}`", n] + [fmt(t[p]) for p in PHASES] +
                        [fmt(t["optimum"] - t["bounds"]), fmt(total), fmt(g["cpu"]),
                         f"{100 * t['sets'] / total:.0f} / {100 * t['optimum'] / total:.0f} / "
                         f"{100 * t['grow'] / total:.0f}"])
    return ("Where `global`'s time goes (CPU time of each step through the public functions: `build_grasp_model`, "
            "the `ClosureModel` constructor = every minimal dependent set, one `PairLp` = frame rows and per-set "
            "bounds, `global_optimum` = bounds + sorting the candidates + the pairs, `grow_regions`):\n\n" +
            table(["instance", "N", "model", "sets", "bounds", "optimum", "grow", "optimum − bounds",
                   "sum", "solve() CPU", "sets / optimum / grow %"], rows))


def closure_section(runs):
    rows = []
    for family in runs.families("fast_test/fc"):
        for n in runs.sizes("fast_test/fc", family):
            c = {w: runs.time(w, family, n, "cpu") for w in
                 ["fast_test/fc", "fast_test/not_fc", "lp_test/fc", "lp_test/not_fc", "qhull_test/fc",
                  "qhull_test/not_fc", "certificate_fast", "certificate_lp"]}
            worst = max(c["fast_test/fc"], c["fast_test/not_fc"])
            q = runs.get("qhull_test/fc", family, n)
            rows.append([f"`{family}`", n, int(runs.get("fast_test/fc", family, n)["sets"]), fmt(c["fast_test/fc"]),
                         fmt(c["fast_test/not_fc"]), fmt(c["lp_test/fc"]), fmt(c["lp_test/not_fc"]),
                         fmt(c["qhull_test/fc"]), fmt(c["qhull_test/not_fc"]),
                         ratio(max(c["qhull_test/fc"], c["qhull_test/not_fc"]), worst),
                         ratio(max(c["lp_test/fc"], c["lp_test/not_fc"]), worst),
                         f"{100 * q['agrees_with_lp']:.0f} %", fmt(c["certificate_fast"]), fmt(c["certificate_lp"]),
                         ratio(c["certificate_lp"], c["certificate_fast"])])
    return ("Force-closure tests of one grasp (CPU time, mean over seeded grasps of each class: FC, and not FC, "
            "where the fast test makes a full pass over the dependent sets, its worst case) and the two "
            "certificates of a box (on global's regions, where force closure binds). qhull: the hull test of "
            "GraspIt! and Dex-Net (`tests/support/wrench_hull.hpp`), scored by how often it gives the LP test's "
            "answer; the ratios divide by the fast test's worst class:\n\n" +
            table(["instance", "N", "sets", "fast, FC", "fast, not FC", "LP, FC", "LP, not FC", "qhull, FC",
                   "qhull, not FC", "qhull / fast", "LP / fast", "qhull agrees", "two corners", "LP certificate",
                   "LP / two corners"], rows))


def baseline_section(runs):
    rows = []
    for family in runs.families("search_zones/centre"):
        for n in runs.sizes("search_zones/centre", family):
            g = runs.get("global", family, n)
            c, r = runs.get("search_zones/centre", family, n), runs.get("search_zones/random", family, n)
            grid = runs.get("grid", family, n)
            rows.append([f"`{family}`", n, fmt(g["cpu"]), number(g["min_length"]),
                         fmt(c["cpu"]), number(c["min_length"]), "yes" if c["certified"] else "NO",
                         fmt(r["cpu"]), fmt(r["per_prototype"]), f"{int(r['prototypes'])} / {int(r['draws'])}",
                         number(r["min_length"]), f"{r['min_length'] / g['min_length']:.3f}",
                         f"{100 * r['certified_share']:.0f} %", ratio(r["cpu"], g["cpu"]),
                         f"{fmt(grid['cpu'])}, {number(grid['min_length'])}"
                         f"{'' if grid['certified'] else ' (not certified)'}" if grid else "—"])
    return ("What a user would pick instead, on the same instances: the search-zone method of Roa & Suárez as "
            "icrcpp implements it (`bench/search_zones.hpp`: quality fraction 0.01, 101 points per edge), from the "
            "centre of global's regions (its best case: no user has that prototype) and from the best of 200 random "
            "FC prototypes (time of all 200, and per prototype; FC prototypes found / grasps drawn; certified = "
            "share of the 200 prototypes' regions that `certify_box` accepts); and the 16-points-per-finger grid "
            "(N = 4; its box is checked only at the grid points). Times are CPU time; global's is that of whole "
            "solve() calls, its two certificates included:\n\n" +
            table(["instance", "N", "global", "global min length", "zones, centre", "min length", "certified",
                   "zones, 200 random", "per prototype", "FC / drawn", "min length", "/ global's", "certified",
                   "time / global's", "grid (time, min length)"], rows))


def subspaces_section(runs):
    rows = []
    for family in runs.families("algorithm1"):
        for n in runs.sizes("algorithm1", family):
            a, e = runs.get("algorithm1", family, n), runs.get("enumeration", family, n)
            rows.append([f"`{family}`", n, int(a["subspaces"]), fmt(a["cpu"]), fmt(e["cpu"]) if e else "—",
                         ratio(e["cpu"], a["cpu"]) if e else "—"])
    return ("Algorithm 1 (all convex FC-subspaces, docs/subspaces.md) against the enumeration of every 4-subset "
            "of forces (CPU time; enumeration up to N = 32):\n\n" +
            table(["instance", "N", "subspaces", "Algorithm 1", "enumeration", "enumeration / Algorithm 1"], rows))


def methods_section(runs):
    names = ["heuristic", "optimize", "lp", "global"]
    cases = {}
    for name, e in runs.other.items():
        m = re.fullmatch(r"methods/(heuristic|optimize|lp|global)/shipped/(.+)", name)
        if m:
            cases.setdefault(m[2], {})[m[1]] = e
    rows = []
    for case, e in sorted(cases.items()):
        rows.append([f"`{case}`"] + [f"{fmt(e[w]['wall'])} ({number(e[w]['min_length'])})" if w in e else "—"
                                     for w in names] + [ratio(e["global"]["wall"], e["lp"]["wall"])
                                                        if "global" in e and "lp" in e else "—"])
    small = []
    for family in runs.families("methods/heuristic"):
        for n in runs.sizes("methods/heuristic", family):
            e = {w: runs.get("methods/" + w, family, n) for w in names}
            small.append([f"`{family}` N = {n}"] + [f"{fmt(e[w]['wall'])} ({number(e[w]['min_length'])})"
                                                     if e[w] else "—" for w in names] +
                         [ratio(e["global"]["wall"], e["lp"]["wall"]) if e["global"] and e["lp"] else "—"])
    return ("The four methods on every shipped problem (`problems/*.json`) and on the binding instances with "
            "N ≤ 8: the result's wall time (min length after growing):\n\n" +
            table(["problem"] + names + ["global / lp"], rows + small))


def quality_section(runs):
    """bench_quality: epsilon of a grasp and of a box against qhull, and
    global with min_quality q > 0 against q = 0."""
    rows = []
    for family in runs.families("quality_box/fcregions"):
        for n in runs.sizes("quality_box/fcregions", family):
            e = {w: runs.get(w, family, n) for w in ("quality_grasp/fcregions", "quality_grasp/qhull",
                                                     "quality_box/fcregions", "quality_box/qhull")}
            if None in e.values():
                continue
            rows.append([f"`{family}`", n, int(e["quality_grasp/fcregions"]["P"]),
                         fmt(e["quality_grasp/fcregions"]["cpu"]), fmt(e["quality_grasp/qhull"]["cpu"]),
                         ratio(e["quality_grasp/qhull"]["cpu"], e["quality_grasp/fcregions"]["cpu"]),
                         fmt(e["quality_box/fcregions"]["cpu"]), fmt(e["quality_box/qhull"]["cpu"]),
                         ratio(e["quality_box/qhull"]["cpu"], e["quality_box/fcregions"]["cpu"]),
                         number(e["quality_box/fcregions"]["epsilon"]), number(e["quality_box/qhull"]["epsilon"])])
    text = ("Ferrari–Canny ε (CPU time): of one grasp (the centre of global's regions), and the worst over a box "
            "(the middle halves of global's regions) by the two hemisphere minima against qhull's ε at the box's "
            "2^N corners:\n\n")
    text += table(["instance", "N", "P", "grasp", "grasp, qhull", "qhull / fcregions", "box", "box, qhull (2^N hulls)",
                   "qhull / fcregions", "box ε", "box ε, qhull"], rows)
    rows = []
    for family in runs.families("threshold/q=half"):
        for n in runs.sizes("threshold/q=half", family):
            zero, half = runs.get("threshold/q=0", family, n), runs.get("threshold/q=half", family, n)
            if not zero:
                continue
            rows.append([f"`{family}`", n, number(half["q"]), fmt(zero["wall"]), fmt(half["wall"]),
                         ratio(half["wall"], zero["wall"]), number(zero["min_length"]), number(half["min_length"]),
                         number(half["upper"]), f"{(half['upper'] - half['min_length']) / half['upper']:.2g}"])
    text += ("\n`global` with `min_quality` q (half the ε of the centre grasp of its q = 0 regions) against q = 0 "
             "(wall: the result's `seconds`); `upper` is the proven bound, the gap relative to it "
             "(docs/quality.md section 7):\n\n")
    return text + table(["instance", "N", "q", "q = 0", "q > 0", "q > 0 / q = 0", "min length, q = 0",
                         "min length, q > 0", "upper, q > 0", "gap"], rows)


THRESHOLD_TITLE = "q > 0 against q = 0 (issue 31)"
FIXED_THRESHOLDS = ["0.02", "0.05"]  # bench_quality.cpp's kFixedThresholds


def threshold_rows(runs):
    """One row per instance and fixed q: global at q = 0 and at q, side by
    side in one run of bench_quality."""
    rows = []
    for family in runs.families("threshold/q=0"):
        for n in runs.sizes("threshold/q=0", family):
            zero = runs.get("threshold/q=0", family, n)
            for q in FIXED_THRESHOLDS:
                e = runs.get(f"threshold/q={q}", family, n)
                if not e:
                    continue
                found = e["found"] > 0
                gap = (e["upper"] - e["min_length"]) / e["min_length"] if found else None
                rows.append([f"`{family}`", n, q, fmt(zero["wall"]), fmt(e["wall"]), ratio(e["wall"], zero["wall"]),
                             number(zero["min_length"]), number(e["min_length"]) if found else "none",
                             number(e["upper"]) if found else "—",
                             ("yes" if e["optimal"] > 0 else "no") if found else "—",
                             "—" if gap is None else f"{gap:.2g}"])
    return rows


def threshold_section(runs, load_line=""):
    """The section THRESHOLD_TITLE: global at q = 0.02 and 0.05 against
    q = 0 on the binding instances with N = 4, 8, 12."""
    rows = threshold_rows(runs)
    if not rows:
        return ""
    ratios = [float(r[5]) for r in rows if r[5] != "—"]
    text = ("`global` with `min_quality` q = 0.02 and 0.05 against q = 0 on the binding instances with N = 4, 8, 12 "
            "(`bench_quality`, `threshold/q=...`, one run, medians; wall = the result's `seconds`). optimal: the "
            "bracket closed (`threshold.regions` \"optimal\", min length within 1e-9 relative of the proven "
            "upper bound); gap = (upper − min length) / min length; none: no region set keeps q. "
            + (load_line + " " if load_line else "") +
            "Reproduce: `bench/bench_threshold.sh` (this section only) or `bench/bench_report.sh`.\n\n")
    text += table(["instance", "N", "q", "q = 0", "q > 0", "q > 0 / q = 0", "min length, q = 0",
                   "min length, q > 0", "upper, q > 0", "optimal", "gap"], rows)
    if ratios:
        text += (f"\nRatio q > 0 / q = 0: median {statistics.median(ratios):.3g}, max {max(ratios):.3g} over "
                 f"{len(ratios)} rows; {sum(1 for r in rows if r[9] == 'yes')} of "
                 f"{sum(1 for r in rows if r[9] != '—')} found results closed.\n")
    return text


def replace_section(text, title, body):
    """`text` (a results file) with the section `## title` replaced by
    `body`, or `body` appended as that section when it has none."""
    section = f"## {title}\n\n{body.rstrip()}\n"
    start = text.find(f"\n## {title}\n")
    if start < 0:
        return text.rstrip("\n") + "\n\n" + section
    end = text.find("\n## ", start + 1)
    return text[:start + 1] + section + (text[end:] if end >= 0 else "")


def library_section(runs, cores):
    one, two = runs.other.get("library/object-24gon/jobs=1"), runs.other.get("library/object-24gon/jobs=2")
    if not one or not two:
        return ""
    return (f"Library of `problems/bench/object-24gon.json` (regular 24-gon, μ = 0.3): every assignment of 4 "
            f"fingers ({int(one['assignments'])} assignments, {int(one['with_regions'])} with regions), default "
            f"method, wall time: `--jobs 1` {fmt(one['wall'])}, `--jobs 2` {fmt(two['wall'])}, speed-up "
            f"{one['wall'] / two['wall']:.2f} on {cores} cores.\n")


def kept_section(results, title):
    """A section of the results file as it is: "Library formats" is measured
    by bench/bench_library_formats.sh (minutes per format, too long for this
    report's run), "HTML report" by bench/bench_html_report.py, "Python:
    threads" by bench/bench_python.py, the two issues' sections by their own
    scripts (bench_global_peers.py, bench_two_binaries.py) or by hand; all
    are written apart from this report's run, so a report keeps them."""
    if not results.exists():
        return ""
    text = results.read_text()
    start = text.find(f"\n## {title}\n")
    if start < 0:
        return ""
    end = text.find("\n## ", start + 1)
    return "\n" + text[start + 1:end if end >= 0 else len(text)].rstrip("\n") + "\n"


def readme_table(runs, header, cores):
    sizes = [4, 8, 12, 16, 32, 64]
    near, alt, star = "nearregular-mu0.01", "alternate-mu0", "star-mu0.02"

    def row(label, what, family, field="cpu"):
        cells = [fmt(runs.time(what, family, n, field)) for n in sizes]
        return [label] + cells + [fitted(runs, what, family, field)]

    def worst(family):
        cells, pts = [], []
        for n in sizes:
            a, b = runs.time("fast_test/fc", family, n, "cpu"), runs.time("fast_test/not_fc", family, n, "cpu")
            t = max(a, b) if a is not None and b is not None else None
            cells.append(fmt(t))
            pts.append((n, t))
        e = exponent(pts)
        ns = [n for n, t in pts if n >= 8 and t]
        return cells + ["—" if e is None else f"N^{e:.2f} ({ns[0]}–{ns[-1]})"]

    rows = [
        row(f"`global`, {near}", "global", near, "wall"),
        row(f"`lp`, {near}", "lp", near, "wall"),
        row(f"`global`, {alt}", "global", alt, "wall"),
        row(f"`lp`, {alt}", "lp", alt, "wall"),
        row(f"`global`, {star} (shared edges, min_gap)", "global", star, "wall"),
        row(f"`lp`, {star}", "lp", star, "wall"),
        ["exact FC test, fast, worst case (not FC), " + near] + worst(near),
        row("exact FC test, fast, FC grasps, " + near, "fast_test/fc", near),
        row("exact FC test, LP, " + near, "lp_test/not_fc", near),
        row("FC test of GraspIt!/Dex-Net (qhull), " + near, "qhull_test/not_fc", near),
        row("certificate of a box, two corners, " + near, "certificate_fast", near),
        row("certificate of a box, LP, " + near, "certificate_lp", near),
        row("Algorithm 1 (all convex FC-subspaces), " + near, "algorithm1", near),
        row("search zones (icrcpp), best of 200 random prototypes, " + near, "search_zones/random", near),
    ]
    text = header + table(["operation"] + [f"N = {n}" for n in sizes] + ["fitted scaling (8+)"], rows)
    text += "\n" + "; ".join(f"`{f}`: {FAMILIES[f]}" for f in (near, alt, star)) + ".\n"
    text += ("\nFast test: the mean over seeded grasps that are not FC (a full pass over the dependent sets, its "
             "worst case) or FC (it stops early); qhull, LP: their not-FC grasps; certificates: on global's "
             "regions; search zones: the method of Roa & Suárez as icrcpp implements it, from 200 random FC "
             "prototypes (`bench/search_zones.hpp`).\n")
    ratio_rows = []
    for n in sizes:
        cells = [str(n)]
        for family in (near, alt, star):
            g, lp = runs.time("global", family, n, "wall"), runs.time("lp", family, n, "wall")
            cells.append(ratio(lp, g))
        fast = [runs.time(w, near, n, "cpu") for w in ("fast_test/fc", "fast_test/not_fc")]
        qh = [runs.time(w, near, n, "cpu") for w in ("qhull_test/fc", "qhull_test/not_fc")]
        cells.append(ratio(max(qh), max(fast)) if None not in fast + qh else "—")
        g, r = runs.get("global", near, n), runs.get("search_zones/random", near, n)
        cells.append(ratio(r["cpu"], g["cpu"]) if g and r else "—")
        cells.append(f"{r['min_length'] / g['min_length']:.3f}" if g and r else "—")
        ratio_rows.append(cells)
    text += "\nRatios, same run:\n\n" + table(
        ["N", f"lp / global, {near}", f"lp / global, {alt}", f"lp / global, {star}",
         "qhull / fast (worst cases)", "search zones / global, time", "search zones / global, min length"],
        ratio_rows)
    lib = library_section(runs, cores)
    return text + ("\n" + lib if lib else "")


def threshold_only(runs_dir, results):
    """`--threshold RUNS RESULTS.md`: rewrites only the section
    THRESHOLD_TITLE of RESULTS.md from a run of bench_quality alone
    (bench/bench_threshold.sh), the rest of the file as it is."""
    runs = Runs(runs_dir)
    info, samples, _, _ = machine(runs)
    load_line = (f"Run {info.get('start')} – {info.get('end')}, commit `{info.get('commit', 'unknown').split()[-1]}`, "
                 f"{info.get('cores')} cores shared, 1-minute load (min / median / max of 5 s samples) "
                 f"{load_summary(samples)}.")
    body = threshold_section(runs, load_line)
    if not body:
        raise SystemExit(f"{runs_dir}: no threshold/q=... benchmarks")
    results.write_text(replace_section(results.read_text() if results.exists() else "", THRESHOLD_TITLE, body))
    print(body)


def main():
    if sys.argv[1] == "--threshold":
        threshold_only(sys.argv[2], pathlib.Path(sys.argv[3]))
        return
    runs_dir, results = sys.argv[1], pathlib.Path(sys.argv[2])
    runs = Runs(runs_dir)
    info, samples, duration, loads = machine(runs)
    cores = info.get("cores", "?")
    commit = info.get("commit", "unknown")
    load_line = (f"1-minute load average during the run (min / median / max of 5 s samples): "
                 f"{load_summary(samples)} on {info.get('cores')} cores; per program: " +
                 ", ".join(f"`{p}` {load_summary(s)}" for p, s in loads.items()))
    header = (f"Medians on {info.get('cpu')} ({info.get('cores')} cores), {info.get('kernel')}, "
              f"{info.get('compiler')}, Release; commit `{commit.split()[-1]}`, {info.get('start')}. "
              f"{load_line}: a shared machine, so absolute times are inflated and noisy; ratios come from this one "
              f"run. Instances: `problems/bench/` (`bench/make_instances.py`), where force closure binds; "
              f"wall = the result's `seconds`, otherwise CPU time. Full report: "
              f"[bench/RESULTS.md](bench/RESULTS.md).\n\n")
    out = ["# Benchmark results\n",
           f"Commit `{commit}`; machine: {info.get('cpu')}, {info.get('cores')} cores, {info.get('kernel')}; "
           f"compiler {info.get('compiler')}; Release; Google Benchmark; run {info.get('start')} – "
           f"{info.get('end')} ({duration / 60:.0f} min of benchmarks).\n",
           load_line + ".\n",
           "Reproduce: `bench/bench_report.sh` on a clean tree (builds Release in `build-bench/`, runs every "
           "program in `bench/`, writes this file and prints the README table; `bench/bench_report.sh DIR` "
           "re-formats a kept run). Every time is the median of the repetitions (5, or 3 single calls for calls "
           "above 0.3 s). Methods are timed by the `seconds` each result reports (wall clock, the computation "
           "without the certificates); everything else is CPU time, except the library (wall time).\n",
           "## README table\n", readme_table(runs, header, cores),
           "## Instances\n", instances_section(runs),
           "## global and lp\n", global_section(runs),
           "## Where global's time goes\n", phases_section(runs),
           "## Force-closure tests and certificates\n", closure_section(runs),
           "## What users would pick instead\n", baseline_section(runs),
           "## Algorithm 1\n", subspaces_section(runs),
           "## The paper's methods\n", methods_section(runs),
           "## Grasp quality and thresholds\n", quality_section(runs),
           f"## {THRESHOLD_TITLE}\n", threshold_section(runs, load_line + "."),
           "## Grasp library\n", library_section(runs, cores)]
    kept = ["Library formats", "HTML report", "Python: threads", "global at scale (issue 32)",
            "Issue 31: global with min_quality, before and after the exact stage"]
    results.write_text("\n".join(out) + "".join(kept_section(results, title) for title in kept))
    print(readme_table(runs, header, cores))


if __name__ == "__main__":
    main()
