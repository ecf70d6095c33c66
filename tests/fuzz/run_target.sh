#!/usr/bin/env bash
# One libFuzzer run of one target, as the suite (label fuzz) and `./run fuzz SECONDS` run it:
#   run_target.sh FUZZER SEEDS WORK SECONDS
# SEEDS is the checked-in corpus (read only); WORK/corpus collects the inputs that reached new
# code and WORK/findings the inputs that crashed, hung or tripped a sanitizer. Exits nonzero on
# a finding; its input is named in the output (rerun it with: FUZZER FILE).
set -euo pipefail
fuzzer=$1 seeds=$2 work=$3 seconds=$4
mkdir -p "$work/corpus" "$work/findings"
# -timeout: an input that takes 10 s is a hang. -rss_limit_mb (libFuzzer's default, stated): a
# process above 2 GB, or one allocation above it, is a finding too.
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/findings/" "$work/corpus" "$seeds"
