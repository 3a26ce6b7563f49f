#!/usr/bin/env bash
# Runs the fuzz targets one after another, each for FUZZ_SECONDS (default 600), with the
# binaries `cargo +nightly fuzz build` made. Logs go to $FUZZ_LOGS (default ./logs), one per target;
# crashing inputs to artifacts/<target>/. Usage: ./run-campaign.sh [target ...]
set -u
cd "$(dirname "$0")"
secs=${FUZZ_SECONDS:-600}
logs=${FUZZ_LOGS:-logs}
bin=${CARGO_TARGET_DIR:-target}/x86_64-unknown-linux-gnu/release
mkdir -p "$logs"
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_net fuzz_fcd fuzz_rinex_obs fuzz_rinex_nav fuzz_config)
for t in "${targets[@]}"; do
    mkdir -p "corpus/$t" "artifacts/$t"
    echo "$(date -u +%FT%TZ) start $t (${secs} s)" >> "$logs/campaign.log"
    "$bin/$t" "corpus/$t" -max_total_time="$secs" -rss_limit_mb=2048 -timeout=10 \
        -artifact_prefix="artifacts/$t/" -print_final_stats=1 > "$logs/$t.log" 2>&1
    rc=$?
    echo "$(date -u +%FT%TZ) end $t exit $rc" >> "$logs/campaign.log"
done
