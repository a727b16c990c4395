#!/usr/bin/python3
"""`global` against what a user would pick instead, side by side from one
run of bench_global and bench_baseline (issue 32's table): the search zones
from one prototype (the centre of global's regions, the method's best case)
and from 200 random FC prototypes, and `lp`, at every N of every family;
and global's fitted scaling exponent per family.

    bench/bench_global_peers.py RUNS     (RUNS holds bench_global.json and
                                          bench_baseline.json)

Times are CPU time; global's and lp's are whole solve() calls with their
two certificates: global's without the quality (SolveOptions::quality
false, `global_certified`: the peers compute none), and with it as
bench_report.py's convention has it (the quality included), lp's with it;
global's wall time (the result's `seconds`) is shown too. The peers'
ratios are to global without the quality, lp's to global with it (both
then compute it). A run from before `global_certified` existed gives
global's call with the quality in both columns.
"""
import sys

from bench_report import Runs, fitted, fmt, number, ratio, table


def main():
    runs = Runs(sys.argv[1])
    rows = []
    for family in runs.families("global"):
        if family.startswith("easy"):
            continue
        for n in runs.sizes("global", family):
            q = runs.get("global", family, n)
            g = runs.get("global_certified", family, n) or q
            c, r = runs.get("search_zones/centre", family, n), runs.get("search_zones/random", family, n)
            lp = runs.get("lp", family, n)
            per = r["per_prototype"] if r else None
            rows.append([f"`{family}`", n, fmt(q["wall"]), fmt(g["cpu"]), fmt(q["cpu"]),
                         fmt(c["cpu"]) if c else "—", ratio(c["cpu"], g["cpu"]) if c else "—",
                         fmt(per), ratio(per, g["cpu"]) if r else "—",
                         fmt(r["cpu"]) if r else "—", ratio(r["cpu"], g["cpu"]) if r else "—",
                         fmt(lp["cpu"]) if lp else "—", ratio(lp["cpu"], q["cpu"]) if lp else "—",
                         number(q["min_length"]), f"{c['min_length'] / q['min_length']:.3f}" if c else "—",
                         f"{r['min_length'] / q['min_length']:.3f}" if r else "—"])
    print(table(["instance", "N", "global (wall)", "global (CPU, certificates)", "global (CPU, and quality)",
                 "zones, 1 prototype (centre)", "/ global", "zones, per random prototype", "/ global",
                 "zones, 200 prototypes", "/ global", "lp (CPU)", "/ global (and quality)", "global min length",
                 "zones 1 / global", "zones 200 / global"], rows))
    certified = "global_certified" if runs.families("global_certified") else "global"
    fits = [[f"`{f}`", fitted(runs, "global", f, "wall"), fitted(runs, certified, f, "cpu"),
             fitted(runs, "global", f, "cpu")]
            for f in runs.families("global") if not f.startswith("easy")]
    print(table(["family", "global (wall)", "global (CPU, certificates)", "global (CPU, and quality)"], fits))


if __name__ == "__main__":
    main()
