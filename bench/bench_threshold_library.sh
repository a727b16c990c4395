#!/usr/bin/env bash
# Issue 31's library under a threshold: `fcregions library` of the 24-gon
# (problems/bench/object-24gon.json) with four fingers at --min-quality Q
# (default 0.05), --jobs 2, method global; prints the wall time, the load
# and the count of lines by kind: with regions whose bracket closed
# (threshold.regions "optimal"), with regions whose bracket is open (the
# relative gap bounds.upper / min_length - 1, its median and largest), no
# regions, pruned (docs/formats.md, "Library files").
#
#   bench/bench_threshold_library.sh CLI [Q] [I/K]
#
# CLI: the fcregions binary. I/K: only shard I of K (a whole library may
# take long on a shared machine). The JSON Lines go to $TMPDIR (default
# /tmp) and are removed at the end.
set -euo pipefail
cli=$(realpath "$1")
q=${2:-0.05}
shard=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/fcregions-threshold-library.XXXXXX")
trap 'rm -rf "$work"' EXIT

args=(library "$here/../problems/bench/object-24gon.json" --fingers 4 --min-quality "$q" --jobs 2 --method global
      --details summary --out "$work/lines.jsonl")
[ -n "$shard" ] && args+=(--shard "$shard")
echo "fcregions ${args[*]}"
echo "load before: $(cut -d ' ' -f 1-3 /proc/loadavg)"
start=$(date +%s.%N)
"$cli" "${args[@]}" 2>"$work/err"
end=$(date +%s.%N)
echo "load after: $(cut -d ' ' -f 1-3 /proc/loadavg)"
echo "wall $(awk "BEGIN { printf \"%.1f\", $end - $start }") s"
/usr/bin/python3 - "$work/lines.jsonl" <<'PY'
import json, statistics, sys
kinds, gaps = {}, []
for line in open(sys.argv[1]):
    j = json.loads(line)
    if j["status"] == "found":
        closed = j["threshold"]["regions"] == "optimal"
        kind = "regions, closed (optimal)" if closed else "regions, open"
        if not closed:
            gaps.append(j["bounds"]["upper"] / j["min_length"] - 1)
    else:
        kind = "pruned" if j["pruned"] else j["status"] if j["status"] != "none" else "no regions"
    kinds[kind] = kinds.get(kind, 0) + 1
print(f"lines {sum(kinds.values())}")
for k, n in sorted(kinds.items()):
    print(f"{k}: {n}")
if gaps:
    print(f"open gaps (upper / lower - 1): median {statistics.median(gaps):.3g}, max {max(gaps):.3g}")
PY
