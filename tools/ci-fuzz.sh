#!/usr/bin/env bash
# CI's fuzzing step: replays every seed (the committed corpus, tests/data/bad/) and runs each
# libFuzzer target for 60 s, two at a time (about 5 minutes on 2 cores with the clang build).
# Exit 1 when any target crashes, leaks, hangs over 2 s or exceeds 512 MB on an input.
set -euo pipefail
exec "$(dirname "$0")/fuzz.sh" "${1:-60}"
