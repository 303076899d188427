#!/usr/bin/env bash
# CI's fuzzing step: replays every seed (the committed corpus, tests/data/bad/) and runs each
# libFuzzer target for SECONDS (default 20; the README's test command and .ci/run pass 60), two
# at a time: the five targets take about 2.5 minutes at 60 s on 2 cores after the clang build.
# Exit 1 when any target crashes, leaks, hangs over 2 s or exceeds 512 MB on an input, or an
# input it accepts exceeds the limits table.
# Usage: tools/ci-fuzz.sh [SECONDS]
set -euo pipefail
# The Python entry points have no libFuzzer target: their property-based tests
# (tests/python/test_contract.py) run with Hypothesis's "fuzz" profile (1000 examples per
# property) against the release build's package when it is there (PYTHON_BUILD, default build).
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
PYTHON_BUILD="${PYTHON_BUILD:-$ROOT/build}"
status=0
"$(dirname "$0")/fuzz.sh" "${1:-20}" || status=1
if [ -d "$PYTHON_BUILD/python/dgap" ] && ! compgen -G "$PYTHON_BUILD/python/dgap/_dgap*.so" >/dev/null; then
  # .ci/run builds only the dgap binary in the release tree: build the extension module too.
  cmake --build "$PYTHON_BUILD" -j2 --target _dgap
fi
if [ -d "$PYTHON_BUILD/python/dgap" ]; then
  HYPOTHESIS_PROFILE=fuzz PYTHONPATH="$PYTHON_BUILD/python" PYTHONDONTWRITEBYTECODE=1 \
    "${PYTHON:-/usr/bin/python3}" -m pytest -q -p no:cacheprovider "$ROOT/tests/python/test_contract.py" ||
    { echo "fuzz: the Python contract's properties failed"; status=1; }
else
  echo "fuzz: no $PYTHON_BUILD/python/dgap: the Python contract's properties not run"
fi
exit $status
