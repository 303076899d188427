#!/usr/bin/env bash
# CI's fuzzing step: replays every seed (the committed corpus, tests/data/bad/) and runs each
# libFuzzer target for SECONDS (default 20; the README's test command and .ci/run pass 60), two
# at a time: the five targets take about 2.5 minutes at 60 s on 2 cores after the clang build.
# Exit 1 when any target crashes, leaks, hangs over 2 s or exceeds 512 MB on an input.
# Usage: tools/ci-fuzz.sh [SECONDS]
set -euo pipefail
exec "$(dirname "$0")/fuzz.sh" "${1:-20}"
