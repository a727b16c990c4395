#!/usr/bin/env bash
# SQLite against JSON Lines (docs/library.md, "SQLite libraries"), measured
# side by side in one run, as ratios: the time `fcregions library` takes to
# write the library of the star 100-gon (bench/make_star_object.py) with
# four fingers, --jobs 2, into a JSON Lines file and into an SQLite library,
# one after the other, REPEATS times (medians; wall time and CPU time, user
# plus system); the same for the stores alone (bench_library_stores replays
# the run's lines into each); then the time of queries of the SQLite library
# (and of the JSON Lines file, when this build's `query` reads one). The two
# libraries must hold the same lines but for `seconds`.
#
#   bench/bench_library_formats.sh CLI [--shard I/K] [--repeats R] [--stores BENCH_LIBRARY_STORES]
#
# CLI: the fcregions binary to measure. --shard I/K: only that shard of the
# 4 421 275 assignments (the whole takes about 5 minutes a format on two
# cores; a shard samples the whole space evenly, so its ratios are the
# whole's, but for the end of the run, which is shorter). --stores: the
# bench_library_stores binary (default: beside CLI, in bench/). Scratch
# files go to $TMPDIR (default /tmp): about 4 GB of JSON Lines, twice that
# while it is ranked, and 5 GB of SQLite at full size.
set -euo pipefail
cli=$(realpath "$1"); shift
shard="" repeats=1 stores="$(dirname "$cli")/bench/bench_library_stores"
while [ $# -gt 0 ]; do
  case "$1" in
    --shard) shard=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --stores) stores=$(realpath "$2"); shift 2 ;;
    *) echo "bench_library_formats.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/fcregions-bench-formats.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
echo "machine: $(nproc) cores, $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1);" \
  "load average at the start $(cut -d ' ' -f 1-3 /proc/loadavg)"
/usr/bin/python3 "$here/make_star_object.py" 100 star100.json
args=(library star100.json --fingers 4 --jobs 2 ${shard:+--shard "$shard"})

# median FILE: the median of the numbers in FILE, one a line.
median() { sort -g "$1" | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

# The library into each store, in turn: wall and CPU seconds, one a line, in FORMAT.wall and FORMAT.cpu.
for r in $(seq "$repeats"); do
  for format in jsonl sqlite; do
    rm -f "lib.$format" "lib.$format"-* "lib.$format".finished
    /usr/bin/time -f "%e %U %S" -o time.txt "$cli" "${args[@]}" --out "lib.$format" 2> "$format.err"
    read -r wall user system < <(tail -n 1 time.txt)
    echo "$wall" >> "$format.wall"
    awk -v u="$user" -v s="$system" 'BEGIN { print u + s }' >> "$format.cpu"
    echo "run $r, $format: wall $wall s, cpu $(tail -n 1 "$format.cpu") s; $(grep '^library' "$format.err")"
  done
done
cmp -s <(sed -E 's/"seconds":[^,}]*//' lib.jsonl) \
  <("$cli" query lib.sqlite --top 0 --json 2> /dev/null | sed -E 's/"seconds":[^,}]*//') ||
  { echo "the SQLite library's lines DIFFER from the JSON Lines file's"; exit 1; }
echo "library ${shard:+(shard $shard) }of the star 100-gon, 4 fingers, --jobs 2, medians of $repeats:"
for format in jsonl sqlite; do
  echo "  $format: wall $(median "$format.wall") s, cpu $(median "$format.cpu") s, $(du -m "lib.$format" | cut -f1) MB"
done
echo "  SQLite / JSON Lines: wall $(ratio "$(median sqlite.wall)" "$(median jsonl.wall)")x," \
  "cpu $(ratio "$(median sqlite.cpu)" "$(median jsonl.cpu)")x (equal lines but for seconds)"

if [ -x "$stores" ]; then
  echo "the stores alone (the run's lines replayed into each, medians of 3):"
  "$stores" star100.json lib.jsonl 3 | sed 's/^/  /'
fi

# query NAME FILE ARGS...: the median wall time of three runs of `fcregions query FILE ARGS`.
query() {
  local name=$1 file=$2; shift 2
  rm -f "q.$name"
  for r in 1 2 3; do
    /usr/bin/time -f "%e" -o time.txt "$cli" query "$file" "$@" > /dev/null 2> query.err || [ $? = 1 ] ||
      { echo "n/a"; return; }
    tail -n 1 time.txt >> "q.$name"
  done
  median "q.$name"
}
echo "query, wall seconds, medians of 3 (SQLite; JSON Lines where this build's query reads it):"
reads_jsonl=0
"$cli" query lib.jsonl --top 1 > /dev/null 2>&1 && reads_jsonl=1
for q in "--top 10" "--edge 7 --top 10" "--edge 7 --edge 7 --edge 30 --top 10" "--min-length 0.05 --top 10" \
  "--top 0 --json"; do
  # shellcheck disable=SC2086
  s=$(query sqlite lib.sqlite $q)
  line="  query $q: SQLite $s s"
  if [ $reads_jsonl = 1 ]; then
    # shellcheck disable=SC2086
    j=$(query jsonl lib.jsonl $q)
    line+=", JSON Lines $j s, SQLite / JSON Lines $(ratio "$s" "$j")x"
  fi
  echo "$line"
done
