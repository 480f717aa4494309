#!/bin/sh
# tools/fuzz.sh TARGET SECONDS: one libFuzzer campaign of a fuzz target
# (fuzz/TARGET.cpp; notation bvh asf amc mot halb synth; docs/fuzzing.md).
# tools/fuzz.sh TARGET --runs N: a reproducible run instead (the CI smoke
# run): N executions with the fixed seed 1, from the seeds alone (a fresh
# corpus folder, build-fuzz/smoke-corpus/TARGET, nothing kept), so that the
# same commit finds the same inputs on every machine.
#
# Configures and builds the fuzz build folder when needed (clang, HAL_FUZZ=ON:
# every library with -fsanitize=fuzzer-no-link,address,undefined; the folder
# is $HAL_FUZZ_BUILD, default build-fuzz), builds the seed corpus in that
# folder from the repository's inputs of the format and a few small files of
# the shared corpus ($HAL_MOCAP_DIR, default ../shared/mocap; large ones cut
# to their first bytes; nothing of it goes into the repository), and runs
# the target for SECONDS with -timeout=1 -rss_limit_mb=2048 and the format's
# dictionary (fuzz/dict/TARGET.dict). The inputs it finds are kept in
# build-fuzz/corpus/TARGET, so the next campaign starts from them. A crash,
# leak, timeout or out-of-memory input is copied to tests/fuzz/TARGET/
# (replayed by ctest in every build once it is fixed) and the script exits 1.
# At the end it prints the executions, the edges covered (libFuzzer's cov:)
# and the time. HAL_FUZZ_SKIP_BUILD=1 runs the target as built (while another
# build of the folder is running). HAL_FUZZ_TIMEOUT=S sets libFuzzer's
# -timeout (default 1 s): it is wall time, so a loaded machine can trip it on
# a cheap input; the CI smoke run uses 5.
set -eu
usage() {
  echo "usage: tools/fuzz.sh TARGET SECONDS | tools/fuzz.sh TARGET --runs N   (TARGET: notation bvh asf amc mot halb synth)" >&2
  exit 2
}
runs=
if [ $# -eq 3 ] && [ "$2" = --runs ]; then
  target=$1 runs=$3
elif [ $# -eq 2 ]; then
  target=$1 seconds=$2
else
  usage
fi
case ${runs:-${seconds:-}} in
  ''|*[!0-9]*) usage ;;
esac
root=$(cd "$(dirname "$0")/.." && pwd)
case " notation bvh asf amc mot halb synth " in
  *" $target "*) ;;
  *) echo "fuzz.sh: error: unknown target '$target' (notation bvh asf amc mot halb synth)" >&2; exit 2 ;;
esac
build=${HAL_FUZZ_BUILD:-$root/build-fuzz}
mocap=${HAL_MOCAP_DIR:-$root/../shared/mocap}

if [ ! -f "$build/build.ninja" ]; then
  launcher=
  command -v ccache >/dev/null && launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ $launcher \
        -DHAL_FUZZ=ON -DHAL_BUILD_TESTS=OFF -DHAL_BUILD_BENCH=OFF -DHAL_INTEROP=OFF -DHAL_BROWSER=OFF >/dev/null
fi
[ "${HAL_FUZZ_SKIP_BUILD:-0}" = 1 ] || nice -n 10 cmake --build "$build" --target "fuzz_$target" -j2 >/dev/null

# Seeds: the repository's inputs of the format, and the corpus's (cut).
seeds=$build/seeds/$target
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus/$target"
copy() { for f in "$@"; do [ -f "$f" ] && cp "$f" "$seeds/"; done; return 0; }
cut_copy() {  # cut_copy BYTES FILE...: each file's first BYTES bytes
  bytes=$1; shift
  for f in "$@"; do [ -f "$f" ] && head -c "$bytes" "$f" > "$seeds/mocap_$(basename "$f")"; done; return 0
}
case $target in
  notation) copy "$root"/examples/*.hal "$root"/tests/lang/*.hal "$root"/tests/fmt/*.input "$root"/tests/cli/codec/*.hal
            max_len=4096 ;;
  bvh) copy "$root"/tests/formats/*.bvh "$root"/examples/skeletons/*.bvh
       cut_copy 6000 "$mocap"/cmu-bvh/daz-friendly/02/02_01.bvh "$mocap"/bandai-namco/dataset-1/*walk_angry*.bvh \
                "$mocap"/cmu-bvh/amc2bvh-raw/16/16_01.bvh
       max_len=8192 ;;
  asf) copy "$root"/tests/formats/*.asf "$mocap"/cmu-amc/02/02.asf "$mocap"/hdm05/bd/HDM_bd.asf
       max_len=8192 ;;
  amc) copy "$root"/tests/formats/*.amc
       cut_copy 4000 "$mocap"/cmu-amc/02/02_01.amc "$mocap"/hdm05/bd/HDM_bd_squat1Reps_001_120.amc
       max_len=8192 ;;
  mot) copy "$root"/tests/fuzz/mot/*
       cut_copy 6000 "$mocap"/gait/opensim-gait2354/subject01_walk1_ik.mot
       max_len=8192 ;;
  halb) copy "$root"/tests/cli/codec/*.halb
        if [ -x "$root/build/hal" ]; then
          for f in "$root"/examples/*.hal "$root"/tests/cli/codec/*.hal; do
            (cd "$(dirname "$f")" && "$root/build/hal" encode "$f" -o "$seeds/$(basename "$f").halb" 2>/dev/null) || true
          done
        fi
        max_len=4096 ;;
  synth) copy "$root"/examples/*.hal
         max_len=1024 ;;
esac
cp "$root"/tests/fuzz/"$target"/* "$seeds/" 2>/dev/null || true

dict=
[ -f "$root/fuzz/dict/$target.dict" ] && dict=-dict=$root/fuzz/dict/$target.dict
artifacts=$build/artifacts/$target
rm -rf "$artifacts"
mkdir -p "$artifacts"
log=$build/fuzz-$target.log
status=0
timeout=${HAL_FUZZ_TIMEOUT:-1}
if [ -n "$runs" ]; then
  corpus=$build/smoke-corpus/$target
  rm -rf "$corpus"
  mkdir -p "$corpus"
  length="-runs=$runs -seed=1"
  budget="$runs runs"
else
  corpus=$build/corpus/$target
  length="-max_total_time=$seconds"
  budget="$seconds s"
fi
start=$(date +%s)
nice -n 15 "$build/fuzz/fuzz_$target" $length -timeout="$timeout" -rss_limit_mb=2048 -max_len=$max_len \
     -print_final_stats=1 -artifact_prefix="$artifacts/" $dict "$corpus" "$seeds" > "$log" 2>&1 || status=$?
elapsed=$(( $(date +%s) - start ))

kept=0
for f in "$artifacts"/*; do
  [ -f "$f" ] || continue
  mkdir -p "$root/tests/fuzz/$target"
  cp "$f" "$root/tests/fuzz/$target/$(basename "$f")"
  echo "kept $(basename "$f") in tests/fuzz/$target/"
  kept=$((kept + 1))
done
executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
edges=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | sed 's/cov: //')
features=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | sed 's/ft: //')
echo "$target: ${executions:-?} executions ($budget), cov: ${edges:-?} edges, ft: ${features:-?}, ${elapsed} s, $kept new crash/timeout/oom/leak inputs (log: $log)"
if [ "$kept" -gt 0 ] || [ "$status" -ne 0 ]; then
  grep -m1 -A12 'ERROR\|fuzz contract broken\|==[0-9]*==' "$log" >&2 || tail -20 "$log" >&2
  exit 1
fi
