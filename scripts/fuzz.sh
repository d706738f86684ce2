#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs them.
#   scripts/fuzz.sh [SECONDS_SCENARIO [SECONDS_CSV]]    (defaults 300 and 300)
#   FUZZ_CI=1 scripts/fuzz.sh 60 60    (what .ci/run does: no merge into the repo)
#   FUZZ_TIMEOUT=S: libFuzzer's per-input timeout (default 10 s).  It counts
#   wall time: on a loaded machine, under nice, a valid input can exceed 10 s
#   with well under a second of CPU time.
# Seeds: fuzz/corpus/<target>/ (kept in the repo, minimised) plus the shipped
# scenarios and tests/bad_inputs.  New inputs go to build-fuzz/corpus/<target>;
# at the end they are merged (-merge=1) back into fuzz/corpus/<target> (not
# with FUZZ_CI=1, which leaves the clone as it was).
# Exit status: non-zero when the targets do not build or link (set -e), or
# when a run found a crash, timeout, leak or out-of-memory input.
# Crashes are written as build-fuzz/crash-* / timeout-* / leak-*.
# Needs: clang (clang++-14) and libclang-rt-14-dev (libFuzzer, sanitizer runtimes).
set -euo pipefail
cd "$(dirname "$0")/.."
T_SCEN=${1:-300}
T_CSV=${2:-300}
CXX=${CXX_FUZZ:-clang++}
LAUNCH=()  # ccache, when there is one: a sanitizer build of the whole project is slow
if command -v ccache >/dev/null 2>&1; then
  LAUNCH=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build-fuzz -DARISIM_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo "${LAUNCH[@]}" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  >/dev/null
cmake --build build-fuzz -j2 --target fuzz_scenario fuzz_csv
rm -f build-fuzz/crash-* build-fuzz/timeout-* build-fuzz/leak-* build-fuzz/oom-*  # findings of this run only

# leaks: yaml-cpp and our code are checked too (detect_leaks on by default)
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# CI runs with a fixed seed: the same inputs in the same order each time, so a
# CI result can be reproduced (a finding shows on every run until it is fixed)
SEED_OPT=()
if [ "${FUZZ_CI:-0}" = 1 ]; then SEED_OPT=(-seed=1); fi
run_target() {  # target seconds seed-dirs...
  local t=$1 secs=$2; shift 2
  [ "$secs" -gt 0 ] || return 0  # 0: skip (libFuzzer would take 0 as "no limit")
  local work=build-fuzz/corpus/$t
  mkdir -p "$work" "fuzz/corpus/$t"
  (cd build-fuzz && ./fuzz/$t "${SEED_OPT[@]}" -max_total_time="$secs" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -print_final_stats=1 \
     -dict=../fuzz/$t.dict "../$work" "../fuzz/corpus/$t" "$@" 2>&1 | tee "fuzz_$t.log" | grep -E "^(#|stat::|==|SUMMARY|INFO: seed)" | grep -vE "^#[0-9]+\s+(NEW|REDUCE|pulse)" || true)
  grep -E "^(Done|stat::number_of_executed_units|INFO: -max_total_time)" "build-fuzz/fuzz_$t.log" | tail -3 || true
  [ "${FUZZ_CI:-0}" = 1 ] && return 0
  # keep a minimised corpus in the repo: the inputs that add coverage beyond the
  # seeds (which are in the repo anyway), at most 2 KB each
  local merged; merged=$(mktemp -d)
  (cd build-fuzz && ./fuzz/$t -merge=1 "$merged" "$@" "../fuzz/corpus/$t" "../$work" >/dev/null 2>&1)
  for f in $(cd build-fuzz && find "$@" -type f); do rm -f "$merged/$(sha1sum "build-fuzz/$f" | cut -c1-40)"; done
  find "$merged" -type f -size +2k -delete
  rm -rf "fuzz/corpus/$t" && mv "$merged" "fuzz/corpus/$t"
  echo "$t: corpus $(ls fuzz/corpus/$t | wc -l) files, $(cat fuzz/corpus/$t/* | wc -c) bytes"
}
run_target fuzz_scenario "$T_SCEN" ../fuzz/seeds/fuzz_scenario ../scenarios ../tests/bad_inputs
run_target fuzz_csv "$T_CSV" ../fuzz/seeds/fuzz_csv ../tests/bad_inputs/csv
# (one `ls` of four globs fails when any of them matches nothing: find lists what there is)
findings=$(find build-fuzz -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'leak-*' -o -name 'oom-*' \))
if [ -n "$findings" ]; then
  echo "FINDINGS:"; echo "$findings"
  exit 1  # also under FUZZ_CI=1: a finding fails CI
fi
echo "fuzz: no findings"
