#!/usr/bin/env python3
"""The table of bench_kinematics: medians with and without the kinematic
limits, and their ratio, from one run's JSON.

    build/bench/bench_kinematics --benchmark_out=k.json --benchmark_out_format=json
    /usr/bin/python3 bench/bench_kinematics_report.py k.json
"""
import json
import sys


def time_text(ns):
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def main(path):
    run = json.load(open(path))
    medians = {}
    for b in run["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        _, method, kind, n = b["run_name"].split("/")[:4]
        assert b["time_unit"] == "ns"
        medians[method, kind, int(n[2:])] = b
    sizes = sorted({n for _, _, n in medians})
    print(f"load average {run['context'].get('load_avg')} on {run['context']['num_cpus']} cores, "
          f"{run['context']['date']}")
    print()
    print("| method | N | without limits | with limits | ratio | min length without / with | gap (global) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for method in ("optimize", "global"):
        for n in sizes:
            free, limits = medians[method, "free", n], medians[method, "limits", n]
            gap = f"{limits['gap']:.2g}" if method == "global" else "—"
            print(f"| `{method}` | {n} | {time_text(free['real_time'])} | {time_text(limits['real_time'])} | "
                  f"{limits['real_time'] / free['real_time']:.3g} | "
                  f"{free['min_length']:.4g} / {limits['min_length']:.4g} | {gap} |")

if __name__ == "__main__":
    main(sys.argv[1])
