#!/usr/bin/env python3
"""Compares two fcregions binaries on every shipped problem.

For each problem file under problems/ (the benchmark instances too), runs
`solve PROBLEM --method all --out FILE` with both binaries and compares the
result files: first the fields a user reads (status, certified, each
region's s, from and to, min_length, quality), to the last bit; then every
other field of the file except timings. Prints one line per problem and a
summary; exits 1 when any answer differs.

  /usr/bin/python3 tools/same_answers.py OLD_BINARY NEW_BINARY [--jobs N]

Use it around a change that must not change any answer (a refactoring).
With --ties, a result whose regions differ but whose status, certified
flag (true), min_length and quality epsilon are the same to the last bit
counts as a tie broken differently (printed "tie", not a failure): for a
change of the order in which equal candidates are visited. With --stats,
the search statistics (`search`: sets, pairs solved, ...) may differ: for a
change that prunes more and must find the same answer.
"""
import argparse
import concurrent.futures
import json
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
TIMINGS = {"seconds", "milliseconds", "wall_seconds"}


def solve(binary, problem, out):
    run = subprocess.run([binary, "solve", str(problem), "--method", "all", "--out", str(out)],
                         capture_output=True, text=True, timeout=1800)
    text = out.read_text() if out.exists() else None
    return run.returncode, json.loads(text) if text else None, run.stderr.strip()


def without_timings(value, ignored=TIMINGS):
    if isinstance(value, dict):
        return {k: without_timings(v, ignored) for k, v in value.items() if k not in ignored}
    if isinstance(value, list):
        return [without_timings(v, ignored) for v in value]
    return value


def user_fields(result):
    regions = [(r.get("finger"), r.get("s"), r.get("from"), r.get("to")) for r in result.get("regions", [])]
    return {"method": result.get("method"), "status": result.get("status"), "certified": result.get("certified"),
            "regions": regions, "min_length": result.get("min_length"), "quality": result.get("quality")}


def tie(x, y):
    """Whether two results are certified boxes of the same min length and quality, to the bit."""
    fields = lambda r: (r.get("status"), r.get("certified"), r.get("min_length"), (r.get("quality") or {}).get("epsilon"))
    return x.get("certified") is True and fields(x) == fields(y)


def compare(problem, old, new, ties=False, stats=False):
    ignored = TIMINGS | ({"search"} if stats else set())
    with tempfile.TemporaryDirectory() as tmp:
        a = solve(old, problem, pathlib.Path(tmp, "a.json"))
        b = solve(new, problem, pathlib.Path(tmp, "b.json"))
    name = problem.relative_to(ROOT)
    if a[0] != b[0]:
        return name, f"exit status {a[0]} -> {b[0]} ({a[2]} / {b[2]})"
    if a[1] is None or b[1] is None:
        return name, None if a[1] == b[1] and a[2] == b[2] else f"output differs: {a[2]!r} / {b[2]!r}"
    ra = a[1] if isinstance(a[1], list) else [a[1]]
    rb = b[1] if isinstance(b[1], list) else [b[1]]
    if len(ra) != len(rb):
        return name, f"{len(ra)} results -> {len(rb)}"
    tied = []
    for x, y in zip(ra, rb):
        if ties and without_timings(x) != without_timings(y) and tie(x, y):
            tied.append(x.get("method"))
            continue
        if user_fields(x) != user_fields(y):
            return name, f"{x.get('method')}: {user_fields(x)} -> {user_fields(y)}"
        if without_timings(x, ignored) != without_timings(y, ignored):
            keys = sorted(k for k in set(x) | set(y)
                          if k not in ignored and without_timings(x.get(k), ignored) != without_timings(y.get(k), ignored))
            return name, f"{x.get('method')}: other fields differ: {', '.join(keys)}"
    return name, (None if not tied else "tie: " + ", ".join(tied))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--ties", action="store_true", help="accept certified results of equal min length")
    parser.add_argument("--stats", action="store_true", help="let the search statistics differ")
    args = parser.parse_args()
    problems = sorted(p for p in (ROOT / "problems").rglob("*.json"))
    differ = tied = 0
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for name, why in pool.map(lambda p: compare(p, args.old, args.new, args.ties, args.stats), problems):
            is_tie = why is not None and why.startswith("tie: ")
            label = "same" if why is None else "tie" if is_tie else "DIFFERS"
            print(f"{label}  {name}" + ("" if why is None else f": {why}"), flush=True)
            differ += why is not None and not is_tie
            tied += is_tie
    print(f"{len(problems) - differ - tied} of {len(problems)} problems: the same answers, to the last bit"
          + (f"; {tied} ties broken differently (certified, same min length and quality)" if tied else "")
          + ("" if not differ else f"; {differ} differ"))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
