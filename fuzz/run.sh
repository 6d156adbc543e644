#!/usr/bin/env bash
# Runs one libFuzzer harness over its committed seed corpus for a time budget.
#   fuzz/run.sh BUILD_DIR NAME SECONDS [WORK_DIR]
# NAME is image, obj, gltf, cli_values, encode, render_options or texture. New inputs go to WORK_DIR/NAME
# (default: a temp folder), crashes to WORK_DIR/artifacts/. Exits non-zero on any finding.
# FUZZ_MALLOC_LIMIT_MB (default 2048, libFuzzer's own) lowers the largest single allocation
# allowed; at 1024 fuzz_image still reports OpenEXR's header reservations (docs/RELIABILITY.md,
# "Still open"); those inputs also run for seconds under ASan (2 GiB of shadow), so one input may
# take FUZZ_TIMEOUT_S (default 30) before it counts as a hang.
set -euo pipefail
build=$1 name=$2 seconds=$3
work=${4:-$(mktemp -d)}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work/$name" "$work/artifacts"
exec "$build/fuzz/fuzz_$name" "$work/$name" "$here/corpus/$name" \
  -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT_S:-30}" -rss_limit_mb=2048 -malloc_limit_mb="${FUZZ_MALLOC_LIMIT_MB:-2048}" -max_len=65536 \
  -artifact_prefix="$work/artifacts/$name-" -print_final_stats=1
