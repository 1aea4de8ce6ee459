#!/bin/bash
# Runs one benchmark program only while the machine is otherwise idle, for docs/performance.md.
#
#   bench/run_quiet.sh OUT.json BINARY [benchmark args...]
#
# Waits until both cores have been at least 90% idle for 10 s, runs BINARY with 10 repetitions in
# random interleaved order (so a change of the host's speed during the run hits every benchmark
# alike and ratios between them stay fair), aggregates only, JSON to OUT.json and the console to
# OUT.json.txt, and accepts the run only if the machine stayed at least 42% idle during it (the
# benchmark itself keeps one of the two cores busy, so a lower figure means another job shared
# the machine). Retries up to 30 times.
set -u
out=$1
shift
idle_and_total() { awk '/^cpu /{print $5 + $6, $2 + $3 + $4 + $5 + $6 + $7 + $8 + $9}' /proc/stat; }
for attempt in $(seq 1 30); do
  quiet=0
  while [ "$quiet" -lt 5 ]; do
    read -r i0 t0 < <(idle_and_total)
    sleep 2
    read -r i1 t1 < <(idle_and_total)
    if [ $((100 * (i1 - i0) / (t1 - t0))) -ge 90 ]; then quiet=$((quiet + 1)); else quiet=0; fi
  done
  read -r i0 t0 < <(idle_and_total)
  "$@" --benchmark_repetitions=10 --benchmark_report_aggregates_only=true \
    --benchmark_enable_random_interleaving=true \
    --benchmark_out="$out" --benchmark_out_format=json >"$out.txt" 2>&1
  read -r i1 t1 < <(idle_and_total)
  idle=$((100 * (i1 - i0) / (t1 - t0)))
  if [ "$idle" -ge 42 ]; then
    echo "clean run on attempt $attempt (machine idle $idle%)"
    exit 0
  fi
  echo "attempt $attempt disturbed (machine idle $idle%)"
done
exit 1
