#!/usr/bin/python3
"""`global` before and after a change, side by side in one run: two fcregions
binaries solve every instance of problems/bench/ with `--method global`,
taking turns, and the medians of the `seconds` each result reports (the
computation without the certificates) are compared, with the fitted scaling
exponent of each family (least-squares slope of log time over log N, from
N = 8 on) for both binaries.

    /usr/bin/python3 bench/bench_two_binaries.py OLD NEW [--repeats 5]
        [--min-quality Q] [--fingers 4,8]

--min-quality solves each instance at that threshold too (`--min-quality
Q`: issue 31's q > 0; a result with no regions has min length none);
--fingers keeps the instances with those N only.

Both binaries must give the same min length on every instance (else exit 1):
this compares times, tools/same_answers.py compares answers.
"""
import argparse
import json
import math
import pathlib
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
NAME = re.compile(r"(?P<family>.+)-N(?P<n>\d+)\.json")


def seconds(binary, problem, out, min_quality=None):
    extra = [] if min_quality is None else ["--min-quality", repr(min_quality)]
    # Exit 1: no regions (a threshold the instance does not reach), still a result.
    done = subprocess.run([binary, "solve", str(problem), "--method", "global", "--out", str(out)] + extra,
                          capture_output=True)
    if done.returncode not in (0, 1):
        raise subprocess.CalledProcessError(done.returncode, done.args, done.stdout, done.stderr)
    result = json.loads(out.read_text())
    return result["seconds"], result.get("min_length")


def exponent(points):
    points = [(math.log(n), math.log(t)) for n, t in points if n >= 8]
    if len(points) < 2:
        return "—"
    mx = statistics.mean(x for x, _ in points)
    my = statistics.mean(y for _, y in points)
    slope = sum((x - mx) * (y - my) for x, y in points) / sum((x - mx) ** 2 for x, _ in points)
    return f"N^{slope:.2f}"


def fmt(t):
    return f"{t * 1e6:.3g} µs" if t < 1e-3 else f"{t * 1e3:.3g} ms" if t < 1 else f"{t:.3g} s"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--min-quality", type=float, default=None)
    parser.add_argument("--fingers", default=None, help="comma-separated N to keep (default: every instance)")
    args = parser.parse_args()
    keep = None if args.fingers is None else {int(n) for n in args.fingers.split(",")}
    rows, by_family, differ = [], {}, False
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp, "result.json")
        for problem in sorted((ROOT / "problems" / "bench").glob("*-N*.json"),
                              key=lambda p: (NAME.fullmatch(p.name)["family"], int(NAME.fullmatch(p.name)["n"]))):
            m = NAME.fullmatch(problem.name)
            if keep is not None and int(m["n"]) not in keep:
                continue
            times = {"old": [], "new": []}
            lengths = {}
            for _ in range(args.repeats):
                for which, binary in (("old", args.old), ("new", args.new)):
                    t, lengths[which] = seconds(binary, problem, out, args.min_quality)
                    times[which].append(t)
            old, new = statistics.median(times["old"]), statistics.median(times["new"])
            differ |= lengths["old"] != lengths["new"]
            rows.append(f"| `{m['family']}` | {m['n']} | {fmt(old)} | {fmt(new)} | {old / new:.2f} |"
                        f" {'same' if lengths['old'] == lengths['new'] else 'DIFFERS'} |")
            by_family.setdefault(m["family"], []).append((int(m["n"]), old, new))
            print(rows[-1], file=sys.stderr, flush=True)
    print("| instance | N | before | after | before / after | min length |\n|---|---:|---:|---:|---:|---|")
    print("\n".join(rows))
    print("\n| family | before | after |\n|---|---:|---:|")
    for family, points in by_family.items():
        print(f"| `{family}` | {exponent([(n, o) for n, o, _ in points])} | {exponent([(n, w) for n, _, w in points])} |")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
