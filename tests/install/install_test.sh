#!/usr/bin/env bash
# install_test.sh BUILD_DIR MODE: the installed package as another project and another user see it.
#   package:    cmake --install into a temporary prefix; a tiny outside project finds dgap with
#               find_package(dgap) and with pkg-config (dgap.pc), builds against dgap::planner
#               and against dgap::baselines, and runs both.
#   relocation: install, move the prefix elsewhere, then run the moved bin/dgap from a folder
#               outside every tree, DGAP_DATA_DIR unset: --version, dgap run on an installed
#               scenario and a one-episode dgap bench (data found beside the executable), and
#               DGAP_DATA_DIR pointing at a copy of the data.
set -euo pipefail
build=$(cd "$1" && pwd)
mode=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/dgap_install_${mode}_XXXXXX")
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"

case "$mode" in
  package)
    cmake -S "$here/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >"$work/consumer.log"
    cmake --build "$work/consumer" >>"$work/consumer.log"
    "$work/consumer/consumer"
    "$work/consumer/consumer_baselines"
    pcdir=$(dirname "$(find "$work/prefix" -name dgap.pc | head -1)")
    flags=$(PKG_CONFIG_PATH="$pcdir" pkg-config --cflags --libs dgap)
    # shellcheck disable=SC2086  # the flags are words
    c++ -std=c++20 -O1 "$here/consumer/main.cpp" -o "$work/consumer_pc" $flags
    "$work/consumer_pc"
    # shellcheck disable=SC2086
    c++ -std=c++20 -O1 "$here/consumer/baselines_main.cpp" -o "$work/consumer_baselines_pc" $flags
    "$work/consumer_baselines_pc"
    echo "install_test: package OK"
    ;;
  relocation)
    mv "$work/prefix" "$work/moved"
    mkdir "$work/elsewhere"
    cd "$work/elsewhere"
    unset DGAP_DATA_DIR
    dgap="$work/moved/bin/dgap"
    "$dgap" --version | grep -q '^dgap [0-9]'
    "$dgap" run "$work/moved/share/dgap/scenarios/empty/empty_00.yaml" >run.json
    grep -q '"outcome"' run.json
    "$dgap" scenarios check "$work/moved/share/dgap/scenarios/empty" >/dev/null
    "$dgap" bench --worlds empty --planners path --trials 1 -j 1 --out bench >/dev/null 2>bench.log
    grep -q '"outcome"' bench/results.jsonl
    test -f bench/summary.md
    cp -r "$work/moved/share/dgap" "$work/data"
    rm -rf "$work/moved/share"
    DGAP_DATA_DIR="$work/data" "$dgap" bench --worlds empty --planners path --trials 1 -j 1 \
      --out bench2 >/dev/null 2>bench2.log
    grep -q '"outcome"' bench2/results.jsonl
    if "$dgap" bench --worlds empty --planners path --trials 1 --out bench3 2>err.log; then
      echo "install_test: no data folder, but dgap bench succeeded" >&2
      exit 1
    fi
    grep -q "DGAP_DATA_DIR" err.log
    echo "install_test: relocation OK"
    ;;
  *)
    echo "install_test: unknown mode $mode" >&2
    exit 2
    ;;
esac
