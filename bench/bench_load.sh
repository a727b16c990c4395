# Sourced by the bench scripts that run programs (bench_report.sh,
# bench_threshold.sh): start_load_sampler FILE writes the 1-minute load
# average every 5 s ("<unix time> <load>" lines) to FILE until the script
# exits, for bench_report.py's load summaries.
start_load_sampler() {
  (while true; do echo "$(date +%s) $(cut -d ' ' -f 1 /proc/loadavg)"; sleep 5; done) >"$1" &
  load_sampler=$!
  trap 'kill "$load_sampler" 2>/dev/null' EXIT
}
