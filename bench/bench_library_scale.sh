#!/usr/bin/env bash
# The library at the size of real objects (docs/library.md, "Size"): peak
# memory (GNU time's maximum resident set) and wall time of `fcregions
# library` on star-shaped objects (bench/make_star_object.py), 4 fingers,
# --jobs 2, for both outputs; then the kill-and-resume check at that size.
#
#   bench/bench_library_scale.sh CLI [REFERENCE_CLI] [--big]
#
# CLI: the fcregions binary to measure. REFERENCE_CLI: another build (e.g.
# the previous release) whose JSON Lines file of the 40-gon must equal CLI's
# line by line but for `seconds`. --big: also the 100-gon (4 421 275
# assignments; about 3.8 GB of JSON Lines, twice that while it is ranked,
# and as much again for SQLite). Scratch files go to $TMPDIR (default /tmp).
set -euo pipefail
cli=$(realpath "$1"); shift
reference=""
big=0
for a in "$@"; do
  if [ "$a" = --big ]; then big=1; else reference=$(realpath "$a"); fi
done
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/fcregions-bench-library.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

# Without `seconds`, one line per line of the file.
strip() { /usr/bin/python3 -c '
import json, sys
for line in open(sys.argv[1]):
    j = json.loads(line); j.pop("seconds"); print(json.dumps(j, sort_keys=True))' "$1"; }

# measure NAME ARGS...: runs the CLI under GNU time, prints its summary, wall time and peak memory.
measure() {
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$name.time" "$@" 2> "$name.err" || true
  read -r wall kb < "$name.time"
  echo "$name: $(grep '^library' "$name.err" || cat "$name.err")"
  echo "$name: wall ${wall} s, peak $((kb / 1024)) MB"
}

for n in 40 $([ $big = 1 ] && echo 100); do
  /usr/bin/python3 "$here/make_star_object.py" "$n" "star$n.json"
  measure "star$n-jsonl" "$cli" library "star$n.json" --fingers 4 --jobs 2 --out "star$n.jsonl"
  measure "star$n-sqlite" "$cli" library "star$n.json" --fingers 4 --jobs 2 --out "star$n.sqlite"
  echo "star$n: JSON Lines $(du -m "star$n.jsonl" | cut -f1) MB, SQLite $(du -m "star$n.sqlite" | cut -f1) MB"
  "$cli" query "star$n.sqlite" --top 0 --json > "star$n-query.jsonl" 2>/dev/null
  cmp -s <(strip "star$n.jsonl") <(strip "star$n-query.jsonl") && echo "star$n: SQLite rows = JSON Lines lines" ||
    { echo "star$n: SQLite rows DIFFER from JSON Lines lines"; exit 1; }
  rm -f "star$n-query.jsonl"
  if [ $big = 1 ] && [ "$n" = 100 ]; then rm -f star100.*; fi
done

if [ -n "$reference" ]; then
  measure star40-reference "$reference" library star40.json --fingers 4 --jobs 2 --out reference.jsonl
  cmp -s <(strip star40.jsonl) <(strip reference.jsonl) && echo "star40: equal to the reference's file, line by line" ||
    { echo "star40: DIFFERS from the reference's file"; exit 1; }
fi

# Ten SIGKILLs at random moments (seeded), then a run to the end: the file
# must equal the uninterrupted one.
for out in killed.jsonl killed.sqlite; do
  RANDOM=16
  kills=0
  for k in $(seq 10); do
    "$cli" library star40.json --fingers 4 --jobs 2 --out "$out" > /dev/null 2>&1 &
    pid=$!
    sleep "$((RANDOM % 30 + 1)).$((RANDOM % 10))e-1"
    kill -KILL "$pid" 2> /dev/null && kills=$((kills + 1)) || true
    wait "$pid" 2> /dev/null || true
  done
  "$cli" library star40.json --fingers 4 --jobs 2 --out "$out" > /dev/null 2> resume.err
  if [ "${out##*.}" = sqlite ]; then "$cli" query "$out" --top 0 --json > "$out.lines" 2>/dev/null; else cp "$out" "$out.lines"; fi
  cmp -s <(strip star40.jsonl) <(strip "$out.lines") && echo "$out: $kills kills, resumed: equal to the uninterrupted run ($(cat resume.err))" ||
    { echo "$out: after $kills kills DIFFERS from the uninterrupted run"; exit 1; }
done
