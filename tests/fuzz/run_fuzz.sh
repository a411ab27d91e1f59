#!/bin/sh
# Runs one fuzz target for SECONDS on its corpus (CORPUS, grown in place) and seeds. Any crash,
# sanitizer report, leak, out-of-memory (2 GB) or hang (10 s for one input) fails, with the input kept
# in FINDINGS. Prints executions, coverage (edges reached) and the corpus size.
# SEED (optional, default 0: a random one) fixes libFuzzer's mutations, so a short run repeats.
# Usage: run_fuzz.sh FUZZER SECONDS CORPUS SEEDS FINDINGS [SEED]
set -eu
fuzzer=$1
seconds=$2
corpus=$3
seeds=$4
findings=$5
seed=${6:-0}
name=$(basename "$fuzzer")
mkdir -p "$corpus" "$findings"
log=$findings/$name.log
status=0
"$fuzzer" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=1048576 -print_final_stats=1 \
  -artifact_prefix="$findings/" "$corpus" "$seeds" > "$log" 2>&1 || status=$?
if [ "$status" != 0 ]; then
  echo "$name: FOUND A PROBLEM (exit $status; input in $findings, log $log)"
  grep -E "ERROR|SUMMARY|runtime error|deadly signal|Test unit written" "$log" | head -8
  exit 1
fi
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
echo "$name: ${execs:-0} executions in $seconds s, coverage ${cov:-0} edges, corpus $(ls "$corpus" | wc -l) inputs, no findings"
