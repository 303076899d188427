#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/) with clang, ASan and UBSan in build-fuzz/ and runs each
# for SECONDS (default 60), two at a time, with a seed corpus made from the committed files
# (scenarios/, worlds/, results/, tests/data/bad/) and, when present, ../shared/arena (read at
# run time, never copied into the tree). Limits per input: 2 s and 512 MB (libFuzzer's
# -timeout and -rss_limit_mb), the bounded-cost target of the input contract.
# Prints exec/s and coverage (cov: edges, ft: features) per target; crashes are in
# build-fuzz/out/artifacts/ — add each to tests/data/bad as a regression case.
# Usage: tools/fuzz.sh [SECONDS] [TARGET...]   (needs clang and libclang-rt-14-dev)
set -euo pipefail
SECONDS_PER_TARGET=${1:-60}
shift || true
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${DGAP_FUZZ_BUILD:-$ROOT/build-fuzz}
TARGETS=${*:-scenario_yaml world_yaml ros_map arena_json results_jsonl}
ARENA=$ROOT/../shared/arena

launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ -DDGAP_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithAsserts -DDGAP_BUILD_TESTS=OFF \
  -DDGAP_BUILD_BENCH=OFF -DDGAP_BUILD_RENDER=OFF "${launcher[@]}" >/dev/null
fuzzers=()
for t in $TARGETS; do fuzzers+=("${t}_fuzzer"); done
cmake --build "$BUILD" -j2 --target "${fuzzers[@]}"

OUT=$BUILD/out
rm -rf "$OUT/seeds"
mkdir -p "$OUT/seeds" "$OUT/corpus" "$OUT/artifacts" "$OUT/logs"
seed() { mkdir -p "$OUT/seeds/$1"; cat > "$OUT/seeds/$1/$2"; }

# Scenario YAML: the committed scenarios and bad cases, their world renamed to the fuzzer's.
for f in "$ROOT"/scenarios/*/*.yaml "$ROOT"/tests/data/bad/scenario/*.yaml; do
  sed 's|^world:.*|world: w.yaml|' "$f" | seed scenario_yaml "$(basename "$(dirname "$f")")_$(basename "$f")"
done
for f in "$ROOT"/worlds/*.yaml "$ROOT"/tests/data/bad/world/*.yaml; do
  seed world_yaml "$(basename "$f")" < "$f"
done
# ROS maps: YAML, a NUL byte, the image.
rosmap_seed() {  # yaml image name
  { sed 's|^image:.*|image: map.img|' "$1"; printf '\0'; cat "$2"; } | seed ros_map "$3"
}
for f in "$ROOT"/tests/data/bad/rosmap/*.yaml; do
  rosmap_seed "$f" "$ROOT/tests/data/bad/rosmap/images/room.pgm" "$(basename "$f")"
done
for img in "$ROOT"/tests/data/bad/rosmap/images/*; do
  rosmap_seed "$ROOT/tests/data/bad/support/map.yaml" "$img" "image_$(basename "$img")"
done
if [ -d "$ARENA/maps" ]; then
  for y in "$ARENA"/maps/*/map.yaml; do
    img=$(dirname "$y")/$(sed -n 's/^image: *//p' "$y")
    if [ -f "$img" ] && [ "$(stat -c %s "$img")" -lt 2000000 ]; then
      rosmap_seed "$y" "$img" "arena_$(basename "$(dirname "$y")")"
    fi
  done
fi
for f in "$ROOT"/tests/data/bad/arena/*.json; do seed arena_json "$(basename "$f")" < "$f"; done
if [ -d "$ARENA/scenarios" ]; then
  for f in "$ARENA"/scenarios/*/*.json; do
    seed arena_json "arena_$(basename "$(dirname "$f")")_$(basename "$f")" < "$f"
  done
fi
for f in "$ROOT"/tests/data/bad/results/*.jsonl; do seed results_jsonl "$(basename "$f")" < "$f"; done
for n in 1 2 3; do
  sed -n "$((n * 100)),$((n * 100 + n - 1))p" "$ROOT/results/results.jsonl" |
    seed results_jsonl "committed_$n.jsonl"
done

run() {  # target
  local t=$1
  mkdir -p "$OUT/corpus/$t" "$OUT/artifacts/$t"
  "$BUILD/tests/fuzz/${t}_fuzzer" -max_total_time="$SECONDS_PER_TARGET" -timeout=2 -rss_limit_mb=512 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$OUT/artifacts/$t/" \
    "$OUT/corpus/$t" "$OUT/seeds/$t" > "$OUT/logs/$t.log" 2>&1
}
status=0
pids=()
names=()
for t in $TARGETS; do
  run "$t" &
  pids+=($!)
  names+=("$t")
  if [ "${#pids[@]}" -ge 2 ]; then
    wait "${pids[0]}" || { echo "fuzz: ${names[0]} found a problem (see $OUT/logs/${names[0]}.log)"; status=1; }
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || { echo "fuzz: ${names[$i]} found a problem (see $OUT/logs/${names[$i]}.log)"; status=1; }
done

printf '| target | seconds | exec/s | cov | ft | corpus | crashes |\n|---|---|---|---|---|---|---|\n'
for t in $TARGETS; do
  log=$OUT/logs/$t.log
  execs=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1 || true)
  cov=$(sed -n 's/.*cov: \([0-9]*\).*/\1/p' <<< "$last")
  ft=$(sed -n 's/.*ft: \([0-9]*\).*/\1/p' <<< "$last")
  corpus=$(sed -n 's/.*corp: \([0-9]*\).*/\1/p' <<< "$last")
  crashes=$(find "$OUT/artifacts/$t" -type f | wc -l)
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$t" "$SECONDS_PER_TARGET" "${execs:-?}" \
    "${cov:-?}" "${ft:-?}" "${corpus:-?}" "$crashes"
done
exit $status
