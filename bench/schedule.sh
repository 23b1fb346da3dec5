#!/usr/bin/env bash
# The runner's scheduling benchmark: bench/schedule.yaml at -j 1 once and at
# -j 2 three times, each on an empty cache but for the deposition (computed
# once first), printing each wall time and the median at -j 2. Usage:
# bench/schedule.sh [PDLAB] (default target/release/pdlab; build it first).
set -euo pipefail
bin=${1:-target/release/pdlab}
exp=$(dirname "$0")/schedule.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" run "$exp" -j 2 --results "$tmp/base/results" --figures "$tmp/base/figures" >/dev/null 2>&1
once() { # jobs
    rm -rf "$tmp/r"
    mkdir -p "$tmp/r/results/cache"
    cp -r "$tmp/base/results/cache/deposit" "$tmp/r/results/cache/"
    local s e
    s=$(date +%s.%N)
    "$bin" run "$exp" -j "$1" --results "$tmp/r/results" --figures "$tmp/r/figures" >/dev/null 2>&1
    e=$(date +%s.%N)
    awk -v s="$s" -v e="$e" 'BEGIN { printf "%.2f", e - s }'
}
echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
echo "-j 1: $(once 1) s"
t=()
for _ in 1 2 3; do t+=("$(once 2)"); done
echo "-j 2: ${t[*]} s; median $(printf '%s\n' "${t[@]}" | sort -g | sed -n 2p) s"
