#!/usr/bin/env bash
# Whole-run benchmarks of `arisim run` (wall time, real-time factor, steps, peak
# RSS), integrator comparison on baseline_passive, and a tolerance-halving check
# on every shipped scenario.  Optionally the kernel micro-benchmarks.
#
# usage: benchmarks/run_benchmarks.sh [--quick] [--kernels] [--aris-only] [--table]
#   --quick     one repetition per run (default REPEAT=3, best wall kept)
#   --kernels   also build and run bench_kernels (Google Benchmark)
#   --aris-only only the section on baseline_aris, the linear models and one orbit
#   --table     only the one-table summary: every shipped time-domain scenario
#               (full at its own settings, linearized, thesis where it applies:
#               wall, real-time factor, steps, evaluations, error against a
#               dopri5 1e-12 reference of the full model), then `arisim rme` on
#               rme_high_gain, `arisim terms --steady` on baseline_passive and
#               the 72-case sweep study_disturber_speed.yaml (--jobs 2).  It is
#               also the first section of a default run.
# environment:
#   ARISIM_BIN  the arisim binary (default: $BUILD_DIR/arisim)
#   BUILD_DIR   build folder used when the binary must be built (default: build)
#   REBUILD=1   run `cmake --build` even when the binary exists
#   JOBS        parallel build jobs (default 2)
#   REPEAT      repetitions of each timed whole run (best wall kept; default 3)
#   WORK        folder for the HDF5 outputs (default: a new /tmp/arisim_bench.XXXX)
#   PY          Python with h5py (default /usr/bin/python3; the pyenv python3 lacks h5py)
#   REF_DIR     --table: keep the 1e-12 references there (REF_DIR/SCENARIO_ref.h5) and reuse
#               them when present, so that they can be computed ahead of the timed runs; a
#               reference is recomputed when its scenario file is newer than it
#
# Wall time is the one `arisim run` prints (model build + equilibrium solve +
# integration + HDF5 output); CPU time (user+sys) and peak RSS come from
# /usr/bin/time -v.  On a shared, loaded machine CPU time is the steadier number:
# the load average is printed at the start and at the end.
set -u -o pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
ARISIM_BIN="${ARISIM_BIN:-$BUILD_DIR/arisim}"
JOBS="${JOBS:-2}"
REPEAT="${REPEAT:-3}"
PY="${PY:-/usr/bin/python3}"
KERNELS=0
ARIS_ONLY=0
TABLE_ONLY=0
for a in "$@"; do
  case "$a" in
    --quick) REPEAT=1 ;;
    --kernels) KERNELS=1 ;;
    --aris-only) ARIS_ONLY=1 ;;
    --table) TABLE_ONLY=1 ;;
    -h|--help) sed -n '2,30p' "$0"; exit 0 ;;
    *) echo "unknown argument: $a" >&2; exit 2 ;;
  esac
done
SC="$ROOT/scenarios"

# ---------------------------------------------------------------- build
build_targets=()
if [[ ! -x "$ARISIM_BIN" || "${REBUILD:-0}" == 1 ]]; then build_targets+=(arisim); fi
if [[ $KERNELS == 1 ]]; then
  build_targets+=(bench_kernels)
  # keep the binary in step with the libraries bench_kernels rebuilds
  [[ "$ARISIM_BIN" == "$BUILD_DIR/arisim" && ! " ${build_targets[*]} " =~ " arisim " ]] && build_targets+=(arisim)
fi
if ((${#build_targets[@]})); then
  if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
    cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release || { echo "configure failed" >&2; exit 1; }
  fi
  cmake --build "$BUILD_DIR" -j"$JOBS" --target "${build_targets[@]}" || { echo "build failed" >&2; exit 1; }
fi
[[ -x "$ARISIM_BIN" ]] || { echo "no arisim binary at $ARISIM_BIN" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "/usr/bin/time is missing (apt-get install time)" >&2; exit 1; }
"$PY" -c "import h5py" 2>/dev/null || { echo "$PY has no h5py (set PY=...)" >&2; exit 1; }

WORK="${WORK:-$(mktemp -d /tmp/arisim_bench.XXXX)}"
mkdir -p "$WORK"
FAILURES=()

echo "# arisim benchmarks  $(date -u +%Y-%m-%dT%H:%M:%SZ)"
echo "# binary:  $ARISIM_BIN"
echo "# commit:  $(git -C "$ROOT" rev-parse --short=12 HEAD 2>/dev/null || echo unknown)$(git -C "$ROOT" diff --quiet HEAD 2>/dev/null || echo ' (+ uncommitted changes)')"
echo "# machine: $(nproc) CPUs, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
echo "# load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# repetitions per timed run: $REPEAT (best wall kept); outputs in $WORK"
echo

# ---------------------------------------------------------------- one run
# run_one TAG SCENARIO [arisim args...]  -> sets R_WALL R_CPU R_SIM R_STEPS R_SAMPLES R_RSS R_OK
# Keeps the repetition with the smallest wall time; the output file is $WORK/TAG.h5.
run_one() {
  local tag="$1" scen="$2"; shift 2
  local out="$WORK/$tag.h5" best="" i line tfile="$WORK/$tag.time" log="$WORK/$tag.log"
  R_OK=0; R_WALL=nan; R_CPU=nan; R_SIM=nan; R_STEPS=nan; R_SAMPLES=nan; R_RSS=nan
  for ((i = 0; i < REPEAT; i++)); do
    if ! /usr/bin/time -v -o "$tfile" "$ARISIM_BIN" run "$scen" -o "$out" --no-progress "$@" >"$log" 2>&1; then
      FAILURES+=("$tag: $(grep -v '^\s*$' "$log" | tail -1)")
      R_OK=0
      return 1
    fi
    line=$(grep '^wrote ' "$log")
    # wrote FILE: N samples over T s simulated, S steps, W s wall (Rx real time)
    local samples sim steps wall rss cpu
    samples=$(sed -E 's/.*: ([0-9]+) samples.*/\1/' <<<"$line")
    sim=$(sed -E 's/.* over ([0-9.eE+-]+) s simulated.*/\1/' <<<"$line")
    steps=$(sed -E 's/.*simulated, ([0-9]+) steps.*/\1/' <<<"$line")
    wall=$(sed -E 's/.*steps, ([0-9.eE+-]+) s wall.*/\1/' <<<"$line")
    rss=$(awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2 / 1024}' "$tfile")
    cpu=$(awk -F: '/User time/ {u = $2} /System time/ {s = $2} END {print u + s}' "$tfile")
    if [[ -z "$best" ]] || awk -v a="$wall" -v b="$best" 'BEGIN {exit !(a < b)}'; then
      best=$wall; R_WALL=$wall; R_CPU=$cpu; R_SIM=$sim; R_STEPS=$steps; R_SAMPLES=$samples
    fi
    # peak RSS: the largest over the repetitions
    if [[ "$R_RSS" == nan ]] || awk -v a="$rss" -v b="$R_RSS" 'BEGIN {exit !(a > b)}'; then R_RSS=$rss; fi
  done
  R_OK=1
}

# max |diff| of the racks' specific force at the CM between two files, in micro-g
# (maxdiff_racks_ug, defined with the one table below)
maxdiff_ug() { maxdiff_racks_ug "$1" "$2"; }

row_fmt="%-34s %9s %9s %9s %8s %9s %8s %9s\n"
print_row() {  # TAG LABEL
  local tag="$1" label="$2"
  if [[ "${WALL[$tag]:-}" == "" ]]; then printf "%-34s  FAILED (see below)\n" "$label"; return; fi
  printf "$row_fmt" "$label" "${SIM[$tag]}" "${WALL[$tag]}" \
    "$(awk -v s="${SIM[$tag]}" -v w="${WALL[$tag]}" 'BEGIN {printf "%.0f", s / w}')" "${CPU[$tag]}" \
    "$(awk -v s="${SIM[$tag]}" -v w="${CPU[$tag]}" 'BEGIN {printf "%.0f", (w > 0 ? s / w : 0)}')" \
    "${STEPS[$tag]}" "${RSS[$tag]}"
}
timed() {  # TAG SCENARIO args...
  local tag="$1"
  if run_one "$@"; then
    WALL[$tag]=$R_WALL; CPU[$tag]=$R_CPU; STEPS[$tag]=$R_STEPS; SIM[$tag]=$R_SIM
    RSS[$tag]=$(printf "%.1f" "$R_RSS")
  fi
}

declare -A WALL CPU STEPS RSS SIM
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {if (a == "" || b == "") print "n/a"; else printf "%.3f", a / b}'; }

# ---------------------------------------------------------------- 0. the one table
# evaluations of a run (root attribute integrator_evaluations)
evals_of() {
  "$PY" -c 'import sys, h5py; f = h5py.File(sys.argv[1], "r"); print(int(f.attrs.get("integrator_evaluations", -1)))' "$1" 2>/dev/null || echo "?"
}
# max |diff| of every rack's /RACK/specific_force_cm between two files [ug]
maxdiff_racks_ug() {
  "$PY" - "$1" "$2" <<'EOF'
import sys, h5py, numpy as np
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
ta, tb = a["/time"][:], b["/time"][:]
n = min(len(ta), len(tb))
if n == 0 or np.max(np.abs(ta[:n] - tb[:n])) > 1e-9:
    print("time-mismatch"); sys.exit(0)
worst = 0.0
for g in a:
    if g != "station" and isinstance(a[g], h5py.Group) and "specific_force_cm" in a[g] and g in b:
        worst = max(worst, float(np.max(np.abs(a[g]["specific_force_cm"][:n] - b[g]["specific_force_cm"][:n]))))
print("%.3e" % (worst / 9.80665e-6))
EOF
}
declare -A FULL_OVER_LIN
one_table() {
  echo "## One table: every shipped time-domain scenario (all orbital terms on)"
  echo "# full: the scenario's own integrator settings; linearized / thesis: exact discretisation (FOH) on the"
  echo "# same output grid; error: max over the racks of |specific force at the CM - reference| [ug], the"
  echo "# reference being the full model with dopri5 at 1e-12 and evaluated accelerations; wall: best of $REPEAT;"
  echo "# cpu: user + system of that run (the steadier number on a loaded machine); / linear: wall/cpu ratios."
  local tfmt="%-24s %-11s %9s %9s %8s %9s %8s %9s %12s %9s\n"
  printf "$tfmt" "scenario" "model" "wall [s]" "RTF" "cpu [s]" "RTF cpu" "steps" "evals" "error [ug]" "/ linear"
  local f s tag m ref ref_ok err rel nfail
  for f in "$SC"/*.yaml; do
    s=$(basename "$f" .yaml)
    grep -q '^name:' "$f" || continue   # a study file (base: ...), not a scenario
    ref="$WORK/tab_${s}_ref.h5"
    if [[ -n "${REF_DIR:-}" && -s "$REF_DIR/${s}_ref.h5" && "$REF_DIR/${s}_ref.h5" -nt "$f" ]]; then
      ref="$REF_DIR/${s}_ref.h5"; ref_ok=1
    else
      REPEAT=1 run_one "tab_${s}_ref" "$f" --integrator dopri5 --set integrator.accuracy=1e-12 \
        --set output.accelerations=evaluated
      ref_ok=$R_OK
      if ((ref_ok)) && [[ -n "${REF_DIR:-}" ]]; then
        mkdir -p "$REF_DIR" && cp "$ref" "$REF_DIR/${s}_ref.h5" && ref="$REF_DIR/${s}_ref.h5"
      fi
    fi
    for m in linearized full thesis; do
      tag="tab_${s}_$m"
      nfail=${#FAILURES[@]}
      if ! run_one "$tag" "$f" --model "$m"; then
        if [[ $m == thesis ]]; then
          # the thesis model covers one rack on a prescribed station: a refusal is no failure
          FAILURES=("${FAILURES[@]:0:$nfail}")
          printf "$tfmt" "$s" "$m" "n/a" "" "" "" "" "" "" ""
        else
          printf "$tfmt" "$s" "$m" "FAILED" "" "" "" "" "" "" ""
        fi
        continue
      fi
      WALL[$tag]=$R_WALL; CPU[$tag]=$R_CPU
      err="no ref"; rel=""
      ((ref_ok)) && err=$(maxdiff_racks_ug "$ref" "$WORK/$tag.h5")
      if [[ $m == full && -n "${WALL[tab_${s}_linearized]:-}" ]]; then
        rel="$(ratio "$R_WALL" "${WALL[tab_${s}_linearized]}")/$(ratio "$R_CPU" "${CPU[tab_${s}_linearized]}")"
        FULL_OVER_LIN[$s]=$rel
      fi
      printf "$tfmt" "$s" "$m" "$R_WALL" "$(awk -v s="$R_SIM" -v w="$R_WALL" 'BEGIN {printf "%.0f", s / w}')" \
        "$R_CPU" "$(awk -v s="$R_SIM" -v w="$R_CPU" 'BEGIN {printf "%.0f", (w > 0 ? s / w : 0)}')" \
        "$R_STEPS" "$(evals_of "$WORK/$tag.h5")" "$err" "$rel"
    done
    rm -f "$WORK"/tab_"${s}"_*.h5
  done
  echo "(targets: full >= 500x real time at < 1e-4 ug and within 3x of linearized; linearized >= 2000x)"
  echo
  echo "## Analyses (whole commands, wall from the shell)"
  local t0 t1 log="$WORK/analysis.log" cmd
  for cmd in "rme $SC/rme_high_gain.yaml --jobs 2 -o $WORK/rme.json" \
             "terms $SC/baseline_passive.yaml --steady" \
             "sweep $SC/study_disturber_speed.yaml --jobs 2 -o $WORK/sweep72.h5"; do
    t0=$(date +%s.%N)
    # shellcheck disable=SC2086
    if "$ARISIM_BIN" $cmd >"$log" 2>&1; then
      t1=$(date +%s.%N)
      printf "  arisim %-66s %8.1f s wall\n" "${cmd//$SC\//scenarios/}" "$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')"
    else
      printf "  arisim %-66s FAILED: %s\n" "${cmd//$SC\//scenarios/}" "$(grep -v '^\s*$' "$log" | tail -1)"
    fi
  done
  echo "(targets: rme under 30 s on 2 cores; terms --steady under 5 s)"
  echo
}
if [[ $ARIS_ONLY == 0 ]]; then one_table; fi
if [[ $TABLE_ONLY == 1 ]]; then
  echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
  exit 0
fi
if [[ $ARIS_ONLY == 0 ]]; then
# ---------------------------------------------------------------- 1. whole runs
echo "## Whole runs (default settings of each scenario; all orbital terms on)"
timed base100 "$SC/baseline_passive.yaml" --duration 100
timed base50 "$SC/baseline_passive.yaml" --duration 50
timed base200 "$SC/baseline_passive.yaml" --duration 200
timed rotating "$SC/rotating_disturber.yaml"
timed station "$SC/station_disturber.yaml"
timed drift "$SC/free_drift.yaml"
printf "$row_fmt" "scenario" "sim [s]" "wall [s]" "RTF wall" "cpu [s]" "RTF cpu" "steps" "RSS [MB]"
print_row base100 "baseline_passive 100 s"
print_row base50 "baseline_passive 50 s"
print_row base200 "baseline_passive 200 s"
print_row rotating "rotating_disturber"
print_row station "station_disturber"
print_row drift "free_drift (one orbit)"
echo
echo "ratios (this run):"
echo "  RSS(200 s)/RSS(50 s)   = $(ratio "${RSS[base200]:-}" "${RSS[base50]:-}")   (flat memory: ~1)"
echo "  RSS(200 s)/RSS(100 s)  = $(ratio "${RSS[base200]:-}" "${RSS[base100]:-}")"
echo "  wall(200 s)/wall(100 s) = $(ratio "${WALL[base200]:-}" "${WALL[base100]:-}")   cpu: $(ratio "${CPU[base200]:-}" "${CPU[base100]:-}")   (linear: ~2)"
echo "  wall(100 s)/wall(50 s)  = $(ratio "${WALL[base100]:-}" "${WALL[base50]:-}")   cpu: $(ratio "${CPU[base100]:-}" "${CPU[base50]:-}")"
echo "  steps(200 s)/steps(100 s) = $(ratio "${STEPS[base200]:-}" "${STEPS[base100]:-}")"
if [[ -n "${WALL[base100]:-}" ]]; then
  rtf=$(awk -v s="${SIM[base100]}" -v w="${WALL[base100]}" 'BEGIN {printf "%.0f", s / w}')
  rtfc=$(awk -v s="${SIM[base100]}" -v w="${CPU[base100]}" 'BEGIN {printf "%.0f", s / w}')
  vw=$(awk -v r="$rtf" 'BEGIN {print (r >= 200 ? "MET" : "NOT MET")}')
  vc=$(awk -v r="$rtfc" 'BEGIN {print (r >= 200 ? "MET" : "NOT MET")}')
  echo "  target, baseline_passive 100 s >= 200x real time: wall ${rtf}x -> $vw; cpu ${rtfc}x -> $vc"
  echo "  (wall depends on the machine's load; cpu is what an idle machine would give, roughly)"
fi
echo

# ---------------------------------------------------------------- 2. integrators
echo "## Integrators on baseline_passive (100 s), max |diff| of /rack/specific_force_cm vs dopri5 @ 1e-12"
timed ref "$SC/baseline_passive.yaml" --set integrator.method=dopri5 --set integrator.accuracy=1e-12
printf "%-12s %9s %9s %9s %8s %9s %14s\n" "method" "accuracy" "wall [s]" "RTF wall" "cpu [s]" "steps" "max diff [ug]"
if [[ -n "${WALL[ref]:-}" ]]; then
  printf "%-12s %9s %9s %9s %8s %9s %14s\n" dopri5 1e-12 "${WALL[ref]}" \
    "$(awk -v s="${SIM[ref]}" -v w="${WALL[ref]}" 'BEGIN {printf "%.0f", s / w}')" "${CPU[ref]}" "${STEPS[ref]}" "(reference)"
fi
for m in dopri5 cvode_adams cvode_bdf arkode_erk rkm; do
  for acc in 1e-8 1e-9 1e-10; do
    tag="int_${m}_${acc}"
    timed "$tag" "$SC/baseline_passive.yaml" --set integrator.method=$m --set integrator.accuracy=$acc
    if [[ -z "${WALL[$tag]:-}" ]]; then
      printf "%-12s %9s  FAILED (see below)\n" "$m" "$acc"; continue
    fi
    d="n/a"; [[ -n "${WALL[ref]:-}" ]] && d=$(maxdiff_ug "$WORK/ref.h5" "$WORK/$tag.h5")
    printf "%-12s %9s %9s %9s %8s %9s %14s\n" "$m" "$acc" "${WALL[$tag]}" \
      "$(awk -v s="${SIM[$tag]}" -v w="${WALL[$tag]}" 'BEGIN {printf "%.0f", s / w}')" "${CPU[$tag]}" "${STEPS[$tag]}" "$d"
  done
done
echo "(steps: accepted steps as each integrator counts them; rkm is Simbody's RK-Merson with Simbody's own error norm)"
echo

# ---------------------------------------------------------------- 3. tolerance halving
# Each shipped scenario at its own integrator.accuracy, at half of it, and at
# 1e-12 (tight reference).  When the steps are capped by integrator.max_step the
# error control is inactive, the step sequence does not change and the halving
# difference is exactly 0: the "vs 1e-12" column is the informative one then.
echo "## Halving integrator.accuracy: max |diff| of /rack/specific_force_cm (criterion < 1e-4 ug)"
printf "%-20s %8s %8s %14s %7s %16s %15s\n" "scenario" "accuracy" "halved" "max diff [ug]" "< 1e-4" "steps def/half" "vs 1e-12 [ug]"
for s in baseline_passive rotating_disturber station_disturber free_drift; do
  acc=$("$ARISIM_BIN" validate "$SC/$s.yaml" 2>/dev/null |
        "$PY" -c 'import json, sys; print(json.load(sys.stdin)["integrator"]["accuracy"])' 2>/dev/null)
  if [[ -z "$acc" ]]; then printf "%-20s  scenario does not validate\n" "$s"; FAILURES+=("$s: validate failed"); continue; fi
  half=$(awk -v a="$acc" 'BEGIN {printf "%.6g", a / 2}')
  ok=1
  REPEAT=1 run_one "tol_${s}_default" "$SC/$s.yaml" || ok=0
  st_def=$R_STEPS
  ((ok)) && { REPEAT=1 run_one "tol_${s}_half" "$SC/$s.yaml" --set integrator.accuracy=$half || ok=0; }
  st_half=$R_STEPS
  if ((ok)); then
    d=$(maxdiff_ug "$WORK/tol_${s}_default.h5" "$WORK/tol_${s}_half.h5")
    pass=$(awk -v d="$d" 'BEGIN {print (d + 0 < 1e-4 ? "yes" : "NO")}')
    dref="FAILED"
    REPEAT=1 run_one "tol_${s}_tight" "$SC/$s.yaml" --set integrator.accuracy=1e-12 &&
      dref=$(maxdiff_ug "$WORK/tol_${s}_tight.h5" "$WORK/tol_${s}_default.h5")
    printf "%-20s %8s %8s %14s %7s %16s %15s\n" "$s" "$acc" "$half" "$d" "$pass" "$st_def/$st_half" "$dref"
  else
    printf "%-20s %8s %8s  FAILED (see below)\n" "$s" "$acc" "$half"
  fi
done
echo

# ---------------------------------------------------------------- 3b. where the time goes
echo "## Diagnostics on baseline_passive 100 s (what the run time is made of)"
timed diag_default "$SC/baseline_passive.yaml"
timed diag_rate10 "$SC/baseline_passive.yaml" --set output.rate=10
terms_off=()
for t in tidal_gravity centripetal coriolis tangential gravity_gradient_torque gravity_gradient_force \
         rotational_coupling external_forces; do terms_off+=(--set "terms.$t=false"); done
timed diag_noterms "$SC/baseline_passive.yaml" "${terms_off[@]}"
timed diag_maxstep1 "$SC/baseline_passive.yaml" --set integrator.max_step=1
printf "$row_fmt" "variant" "sim [s]" "wall [s]" "RTF wall" "cpu [s]" "RTF cpu" "steps" "RSS [MB]"
print_row diag_default "default (100 Hz output, 0.1 s cap)"
print_row diag_rate10 "output.rate=10 Hz"
print_row diag_noterms "all 8 orbital terms off"
print_row diag_maxstep1 "integrator.max_step=1 s"
if [[ -n "${WALL[diag_maxstep1]:-}" && -n "${WALL[ref]:-}" ]]; then
  echo "  max_step=1 s: max |diff| vs dopri5 @ 1e-12 = $(maxdiff_ug "$WORK/ref.h5" "$WORK/diag_maxstep1.h5") ug"
fi
echo

fi  # ARIS_ONLY

# ---------------------------------------------------------------- 3c. ARIS, linear models, one orbit
# baseline_aris 100 s (every orbital term on, 100 Hz output): the full model
# with the scenario's integrator and with ARIS_METHODS; the exact-discretised
# linear models (--model linearized: the full model linearised, controller
# included; --model thesis) on the same scenario and output grid; and the
# one-orbit scenario at 1 and 2 orbits (wall time and peak RSS).
ARIS_RUNS="${ARIS_RUNS:-cvode_bdf:1e-7 cvode_bdf:1e-9 dopri5:1e-7}"   # method:accuracy
atag() { echo "aris_${1%%:*}_${1##*:}"; }
echo "## baseline_aris 100 s (all orbital terms on, 100 Hz output) and the exact-discretised linear models"
timed aris_ref "$SC/baseline_aris.yaml" --integrator dopri5 --set integrator.accuracy=1e-12 --set output.accelerations=evaluated
timed aris_default "$SC/baseline_aris.yaml"
for r in $ARIS_RUNS; do timed "$(atag "$r")" "$SC/baseline_aris.yaml" --integrator "${r%%:*}" --set integrator.accuracy="${r##*:}"; done
timed aris_lin "$SC/baseline_aris.yaml" --model linearized
timed aris_thesis "$SC/baseline_aris.yaml" --model thesis
printf "$row_fmt" "run" "sim [s]" "wall [s]" "RTF wall" "cpu [s]" "RTF cpu" "steps" "RSS [MB]"
print_row aris_ref "full, dopri5 @ 1e-12 (reference)"
print_row aris_default "full, scenario default"
for r in $ARIS_RUNS; do print_row "$(atag "$r")" "full, ${r%%:*} @ ${r##*:}"; done
print_row aris_lin "linearized (FOH at 0.01 s)"
print_row aris_thesis "thesis + linear ARIS (FOH)"
declare -A ERR
if [[ -n "${WALL[aris_ref]:-}" ]]; then
  for t in aris_default $(for r in $ARIS_RUNS; do atag "$r"; done) aris_lin aris_thesis; do
    [[ -n "${WALL[$t]:-}" ]] || continue
    ERR[$t]=$(maxdiff_ug "$WORK/aris_ref.h5" "$WORK/$t.h5")
    echo "  $t: max |f - f_ref| = ${ERR[$t]} ug"
  done
fi
if [[ -n "${WALL[aris_default]:-}" && -n "${ERR[aris_default]:-}" ]]; then
  rtf=$(awk -v s="${SIM[aris_default]}" -v w="${WALL[aris_default]}" 'BEGIN {printf "%.0f", s / w}')
  rtfc=$(awk -v s="${SIM[aris_default]}" -v w="${CPU[aris_default]}" 'BEGIN {printf "%.0f", (w > 0 ? s / w : 0)}')
  for need in 200 500; do
    v=$(awk -v r="$rtf" -v e="${ERR[aris_default]}" -v n="$need" 'BEGIN {print (r >= n && e < 1e-4 ? "MET" : "NOT MET")}')
    echo "  target, baseline_aris 100 s (scenario settings) >= ${need}x real time at < 1e-4 ug: wall ${rtf}x (cpu ${rtfc}x), ${ERR[aris_default]} ug -> $v"
  done
fi
echo "ratios (this run):"
for t in aris_default $(for r in $ARIS_RUNS; do atag "$r"; done); do
  echo "  wall($t)/wall(linearized) = $(ratio "${WALL[$t]:-}" "${WALL[aris_lin]:-}")   cpu: $(ratio "${CPU[$t]:-}" "${CPU[aris_lin]:-}")   (target <= 10)"
done
echo "  (target: baseline_aris 100 s >= 500x real time at an error < 1e-4 ug)"
echo
echo "## one_orbit_quasi_steady: 1 and 2 orbits (duration independence of memory)"
timed orbit1 "$SC/one_orbit_quasi_steady.yaml"
timed orbit2 "$SC/one_orbit_quasi_steady.yaml" --duration 11108
printf "$row_fmt" "run" "sim [s]" "wall [s]" "RTF wall" "cpu [s]" "RTF cpu" "steps" "RSS [MB]"
print_row orbit1 "one orbit (5554 s)"
print_row orbit2 "two orbits (11108 s)"
echo "  RSS(2 orbits)/RSS(1 orbit) = $(ratio "${RSS[orbit2]:-}" "${RSS[orbit1]:-}")   wall: $(ratio "${WALL[orbit2]:-}" "${WALL[orbit1]:-}")"
echo "  (targets: one orbit < 30 s wall, peak RSS < 200 MB and independent of duration)"
echo

# ---------------------------------------------------------------- 4. kernels
if [[ $KERNELS == 1 ]]; then
  echo "## Kernel micro-benchmarks (bench_kernels)"
  "$BUILD_DIR/benchmarks/bench_kernels" --benchmark_repetitions="${REPEAT}" --benchmark_report_aggregates_only=true 2>&1 ||
    FAILURES+=("bench_kernels failed")
  echo
fi

echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
if ((${#FAILURES[@]})); then
  echo "## FAILURES"
  printf '  %s\n' "${FAILURES[@]}"
  exit 1
fi
