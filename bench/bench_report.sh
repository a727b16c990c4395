#!/usr/bin/env bash
# Builds fcregions (Release) with its benchmarks in build-bench/, runs every
# bench program (5 repetitions of each benchmark, medians), and prints the
# markdown report of bench/RESULTS.md on stdout: the machine, the median
# time of every operation per number of fingers N, the ratios between
# methods measured in this same run, and scaling exponents fitted over N.
#
# Usage: bench/bench_report.sh > bench/RESULTS.md
#        bench/bench_report.sh DIR    (only the table, from the JSON of a run kept in DIR)
# Needs: cmake, g++, libbenchmark-dev (see .ci/setup), python3.
# The JSON of the last run stays in build-bench/results/.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-bench
runs=${1:-}
if [ -z "$runs" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DFCREGIONS_BUILD_BENCH=ON -DFCREGIONS_BUILD_TESTS=OFF >/dev/null
  cmake --build "$build" -j "$(nproc)" >/dev/null
  runs=$build/results
  rm -rf "$runs" && mkdir -p "$runs"
  for program in "$build"/bench/bench_*; do
    [ -f "$program" ] && [ -x "$program" ] || continue
    name=$(basename "$program")
    echo "running $name ..." >&2
    "$program" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true --benchmark_min_time=0.2 \
      --benchmark_out="$runs/$name.json" --benchmark_out_format=json >"$runs/$name.log" 2>&1 ||
      { cat "$runs/$name.log" >&2; exit 1; }
  done
fi

python3 - "$runs" "$(git describe --always --dirty 2>/dev/null || echo unknown)" <<'EOF'
import glob, json, math, os, platform, re, subprocess, sys

runs, commit = sys.argv[1], sys.argv[2]
SIZES = [4, 8, 16, 32, 64]
UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}

# median[(operation, N)] = {"seconds": ..., counters...}, of bench_baseline
median = {}
other = []  # benchmarks not named OPERATION/N=<n>
for path in sorted(glob.glob(os.path.join(runs, "*.json"))):
    program = os.path.basename(path)[:-5]
    data = json.load(open(path))
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = re.sub(r"/(real_time|manual_time|repeats:\d+|min_time:[0-9.]+|iterations:\d+)", "", b["run_name"])
        # Wall (or manual) time where the benchmark asked for it, CPU time
        # otherwise: steadier on a shared machine.
        field = "real_time" if re.search(r"/(real|manual)_time", b["run_name"]) else "cpu_time"
        entry = dict(b, seconds=b[field] * UNIT[b["time_unit"]])
        m = re.fullmatch(r"([a-z0-9_]+)/N=(\d+)", name)
        if m and program == "bench_baseline":
            median[(m.group(1), int(m.group(2)))] = entry
        else:
            other.append((program, name, entry["seconds"]))
    if program == "bench_baseline" or "context" not in globals():
        context = data["context"]

def t(op, n):
    e = median.get((op, n))
    return e["seconds"] if e else None

def fmt(seconds):
    if seconds is None:
        return "—"
    for unit, scale in (("s", 1), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if seconds >= scale:
            return f"{seconds / scale:.3g} {unit}"
    return f"{seconds / 1e-9:.3g} ns"

def ratio(a, b):
    return f"{a / b:.3g}" if a is not None and b else "—"

def exponent(op):
    # Least-squares slope of log(time) over log(N), from N = 8 on: at N = 4
    # fixed costs dominate.
    pts = [(math.log(n), math.log(t(op, n))) for n in SIZES if n >= 8 and t(op, n)]
    if len(pts) < 2:
        return "—"
    k = len(pts)
    sx = sum(x for x, _ in pts); sy = sum(y for _, y in pts)
    sxx = sum(x * x for x, _ in pts); sxy = sum(x * y for x, y in pts)
    slope = (k * sxy - sx * sy) / (k * sxx - sx * sx)
    ns = [n for n in SIZES if n >= 8 and t(op, n)]
    return f"N^{slope:.2f} ({ns[0]}–{ns[-1]})"

def machine():
    cpu = platform.processor() or "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        kb = int(next(l for l in open("/proc/meminfo") if l.startswith("MemTotal")).split()[1])
        mem = f", {kb / 2**20:.0f} GiB"
    except (OSError, StopIteration):
        pass
    compiler = subprocess.run(["c++", "--version"], capture_output=True, text=True).stdout.splitlines()
    return (f"{cpu}, {context['num_cpus']} cores{mem}; {platform.system()} {platform.release()}; "
            f"{compiler[0] if compiler else 'c++'}; Google Benchmark, Release build; "
            f"commit {commit}; {context['date']}; load average {context.get('load_avg', [float('nan')])[0]:.1f} "
            "when bench_baseline started")

ROWS = [
    ("exact FC test, LP (`test_grasp`)", "fc_test_lp"),
    ("exact FC test, fast (`FastClosure::test`)", "fc_test_fast"),
    ("certificate of a box, LP (`certify_box`)", "certificate_lp"),
    ("certificate of a box, two corners (`FastClosure::certify`)", "certificate_fast"),
    ("minimal dependent sets (`FastClosure` setup)", "dependent_sets"),
    ("Algorithm 1 (all convex FC-subspaces)", "algorithm1"),
    ("heuristic", "heuristic"),
    ("optimize", "optimize"),
    ("lp", "lp"),
    ("global", "global"),
    ("naive grid baseline (16^N grasps)", "grid_baseline"),
    ("library: regular 12-gon, 1365 assignments, all cores", "library_12gon"),
]

out = []
out.append("# Benchmark results\n")
out.append(f"Machine: {machine()}.\n")
out.append("Reproduce: `bench/bench_report.sh > bench/RESULTS.md` (builds Release in `build-bench/`, "
           "runs every program in `bench/`, 5 repetitions each; medians). The first tables come from "
           "`bench_baseline`, which times everything in one run; the other programs' tables follow. Problems: an irregular convex "
           "polygon of max(12, N) edges, one finger per edge, friction 0.3 (`bench/bench_baseline.cpp`). "
           "Times are CPU time, except for the methods (the `seconds` each result reports: the computation, "
           "without the certificates) and the library (wall time, several threads). The FC tests are the mean "
           "over 64 seeded random grasps (FC or not); the certificates certify the global method's "
           "regions (an independent box).\n")
out.append("## Median time per operation\n")
out.append("| operation | " + " | ".join(f"N = {n}" for n in SIZES) + " | fitted scaling |")
out.append("|---|" + "---:|" * len(SIZES) + "---|")
for label, op in ROWS:
    out.append(f"| {label} | " + " | ".join(fmt(t(op, n)) for n in SIZES) + f" | {exponent(op)} |")
out.append("")
out.append("Fitted scaling: the least-squares slope of log(time) over log(N), from N = 8 on (at N = 4 "
           "fixed costs dominate). “—”: not run at that size. The paper's methods enumerate O(N^4) convex FC-subspaces; at N = 32 "
           "one heuristic solve takes about 20 s and one lp solve about 50 s on this machine, so they stop "
           "at N = 16. The grid baseline tests 16^N grasps (4.3·10^9 at N = 8): N = 4 only.\n")

shares = [median[("fc_test_fast", n)]["fc_share"] for n in SIZES if ("fc_test_fast", n) in median]
if shares:
    share = (f"{100 * min(shares):.0f} %" if min(shares) == max(shares)
             else f"{100 * min(shares):.0f}–{100 * max(shares):.0f} %")
    out.append(f"Of the random grasps, {share} are FC. On an FC grasp the "
               "fast test stops at the first two sets that show it; a grasp that is not FC costs a full pass "
               "over the dependent sets, as the two-corner certificate always makes (two passes).\n")

out.append("## Ratios, same run\n")
out.append("| N | heuristic / lp | optimize / lp | global / lp | grid baseline / lp | grid baseline / global |")
out.append("|---:|---:|---:|---:|---:|---:|")
for n in SIZES:
    if t("lp", n) is None:
        continue
    out.append(f"| {n} | {ratio(t('heuristic', n), t('lp', n))} | {ratio(t('optimize', n), t('lp', n))} | "
               f"{ratio(t('global', n), t('lp', n))} | {ratio(t('grid_baseline', n), t('lp', n))} | "
               f"{ratio(t('grid_baseline', n), t('global', n))} |")
out.append("")

out.append("## Minimum region length found\n")
out.append("| N | heuristic | optimize | lp | global | grid baseline |")
out.append("|---:|---:|---:|---:|---:|---:|")
for n in SIZES:
    cells = []
    for op in ("heuristic", "optimize", "lp", "global", "grid_baseline"):
        e = median.get((op, n))
        cells.append("—" if e is None else f"{e['min_length']:.4g}" +
                     ("" if op == "grid_baseline" or e.get("certified", 1) else " (NOT certified)"))
    if any(c != "—" for c in cells):
        out.append(f"| {n} | " + " | ".join(cells) + " |")
out.append("")
out.append("The grid baseline's box is not certified: only its 16^N sample grasps were tested.\n")
lib = median.get(("library_12gon", 4))
if lib:
    out.append(f"Library: {int(lib['assignments'])} assignments, {int(lib['with_regions'])} with regions.\n")

# The other programs' benchmarks, one table each: a row per name with its
# N=<n> part taken out into the columns.
programs = []
for program, name, seconds in other:
    if program not in programs:
        programs.append(program)
for program in programs:
    rows, columns = {}, []
    for p, name, seconds in other:
        if p != program:
            continue
        m = re.search(r"/N=(\d+)", name)
        column = f"N = {m.group(1)}" if m else "median"
        row = re.sub(r"/N=\d+", "", name)
        rows.setdefault(row, {})[column] = seconds
        if column not in columns:
            columns.append(column)
    columns.sort(key=lambda c: (c == "median", int(c[4:]) if c != "median" else 0))
    out.append(f"## {program}\n")
    out.append("| benchmark | " + " | ".join(columns) + " |")
    out.append("|---|" + "---:|" * len(columns))
    for row, cells in rows.items():
        out.append(f"| `{row}` | " + " | ".join(fmt(cells.get(c)) for c in columns) + " |")
    out.append("")
print("\n".join(out))
EOF
