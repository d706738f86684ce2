#!/usr/bin/env bash
# Checks that CI fails when the link of a fuzz target is broken.
#   scripts/check_fuzz_ci_fails.sh
# In a copy of the tree (build/fuzz-ci-check/tree: the files git tracks or
# would track, uncommitted changes included), fuzz_scenario is linked with
# arisim_base (the project's headers and the third-party libraries) instead of
# arisim_model (the project's code), so its source compiles and its link
# fails with undefined references, as when a library the loader needs is
# left out.  The copy's CI fuzz step (.ci/fuzz_step, the command .ci/run ends
# with, under set -e) is then run there.
# Exit status: 0 when that step exits non-zero naming an undefined reference
# (CI fails, as it must); 1 when it exits 0 (CI would pass a broken fuzz
# target); 2 when it cannot check (no clang++ or libFuzzer, the link line not
# found).  The log is kept in build/fuzz-ci-check/fuzz_step.log; the copy is removed.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang++ >/dev/null 2>&1 ||
   ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "check_fuzz_ci_fails: clang++ or libFuzzer (libclang-rt-14-dev) missing: CI builds no fuzz target, nothing to check"
  exit 2
fi
grep -q '^\.ci/run$' <(git ls-files .ci) || { echo "check_fuzz_ci_fails: not in a clone"; exit 2; }
grep -q '^bash \.ci/fuzz_step' .ci/run || { echo "check_fuzz_ci_fails: .ci/run does not run .ci/fuzz_step"; exit 2; }
grep -q '^set -euo pipefail' .ci/run || { echo "check_fuzz_ci_fails: .ci/run does not stop on a failed step"; exit 2; }

dir=build/fuzz-ci-check
copy=$dir/tree
rm -rf "$copy"
mkdir -p "$copy"
trap 'rm -rf "$copy"' EXIT
git ls-files -z --cached --others --exclude-standard |
  tar --null --ignore-failed-read -T - -cf - 2>/dev/null | tar -xf - -C "$copy"
link='set(ARISIM_FUZZ_LIBS_fuzz_scenario arisim_model)'
grep -qF "$link" "$copy/fuzz/CMakeLists.txt" ||
  { echo "check_fuzz_ci_fails: '$link' not found in fuzz/CMakeLists.txt: update this script"; exit 2; }
sed -i "s/^set(ARISIM_FUZZ_LIBS_fuzz_scenario arisim_model)/set(ARISIM_FUZZ_LIBS_fuzz_scenario arisim_base)/" \
  "$copy/fuzz/CMakeLists.txt"
echo "check_fuzz_ci_fails: fuzz_scenario linked with arisim_base instead of arisim_model in $copy; running .ci/fuzz_step there"
set +e
(cd "$copy" && bash .ci/fuzz_step) >"$dir/fuzz_step.log" 2>&1
rc=$?
set -e
undefined=$(grep -m3 -E "undefined reference to|undefined symbol" "$dir/fuzz_step.log" || true)
if [ "$rc" -ne 0 ] && [ -n "$undefined" ]; then
  echo "$undefined" | sed 's/^/  /'
  echo "check_fuzz_ci_fails: ok: the CI fuzz step exits $rc on the broken link (log: $dir/fuzz_step.log)"
  exit 0
fi
tail -20 "$dir/fuzz_step.log"
if [ "$rc" -eq 0 ]; then
  echo "check_fuzz_ci_fails: FAILED: the CI fuzz step exits 0 with a fuzz target that cannot link"
  exit 1
fi
echo "check_fuzz_ci_fails: the CI fuzz step exits $rc, but not on an undefined reference (see the log above)"
exit 2
