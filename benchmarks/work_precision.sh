#!/usr/bin/env bash
# Work-precision study: for each scenario, each integrator and a range of
# tolerances, the error in the rack CM specific force against a tight-tolerance
# reference, max over the run of |f_rack_cm - f_ref| (every axis, every output
# sample) in micro-g, against the wall time `arisim run` prints itself (and
# cpu time from /usr/bin/time).  Writes WORK/work_precision_SCENARIO.csv and
# prints a table; `arisim plot CSV` turns the CSVs into figures.
#
# usage: benchmarks/work_precision.sh [SCENARIO ...]   (default: baseline_aris)
# environment:
#   ARISIM_BIN  (default: build/arisim)     WORK  (default: a new /tmp/arisim_wp.XXXX)
#   METHODS     (default: "dopri5 cvode_bdf cvode_adams arkode_erk arkode_dirk arkode_imex rkm cpodes")
#   TOLS        (default: "1e-6 1e-7 1e-8 1e-9 1e-10")
#   REF         reference "method:accuracy" (default: dopri5:1e-12); a second
#               reference REF2 (default: cvode_bdf:1e-12) is compared with it
#               to show how far the reference itself can be trusted
#   DURATION    run length [s] (default: the scenario's)
#   TIMEOUT     seconds per run (default 120): a slower run is reported as timeout
#   REF_SET     extra --set for the two reference runs (default
#               output.accelerations=evaluated: the reference samples
#               evaluate the dynamics whatever the scenario's setting)
#   SET         extra --set for every other run (default none: the scenario's own)
#   PY          Python with h5py (default /usr/bin/python3)
# The machine may be shared: the ratios between rows of one run are the
# meaningful numbers; the load average is printed at the start and the end.
set -u -o pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ARISIM_BIN="${ARISIM_BIN:-$ROOT/build/arisim}"
PY="${PY:-/usr/bin/python3}"
WORK="${WORK:-$(mktemp -d /tmp/arisim_wp.XXXX)}"
METHODS="${METHODS:-dopri5 cvode_bdf cvode_adams arkode_erk arkode_dirk arkode_imex rkm cpodes}"
TOLS="${TOLS:-1e-6 1e-7 1e-8 1e-9 1e-10}"
REF="${REF:-dopri5:1e-12}"
REF2="${REF2:-cvode_bdf:1e-12}"
TIMEOUT="${TIMEOUT:-120}"
REF_SET="${REF_SET:-output.accelerations=evaluated}"
SET="${SET:-}"
mkdir -p "$WORK"
SCENARIOS=("$@")
((${#SCENARIOS[@]})) || SCENARIOS=(baseline_aris)
dur_args=()
[[ -n "${DURATION:-}" ]] && dur_args=(--duration "$DURATION")

echo "# work-precision  $(date -u +%Y-%m-%dT%H:%M:%SZ)  commit $(git -C "$ROOT" rev-parse --short=12 HEAD 2>/dev/null)$(git -C "$ROOT" diff --quiet HEAD 2>/dev/null || echo ' (+ uncommitted)')"
echo "# load average at start: $(cut -d' ' -f1-3 /proc/loadavg); outputs in $WORK"

# run TAG SCENARIO METHOD ACCURACY -> prints "wall cpu steps" or "fail"/"timeout"
# (an optional 5th argument: one more key=value for --set)
run() {
  local tag="$1" sc="$2" m="$3" acc="$4" log="$WORK/$1.log" tf="$WORK/$1.time"
  local extra=()
  [[ -n "${5:-}" ]] && extra=(--set "$5")
  timeout "$TIMEOUT" /usr/bin/time -v -o "$tf" "$ARISIM_BIN" run "$sc" -o "$WORK/$tag.h5" --no-progress \
    --integrator "$m" --set integrator.accuracy="$acc" "${extra[@]}" "${dur_args[@]}" >"$log" 2>&1
  local rc=$?
  if ((rc == 124)); then echo timeout; return; fi
  if ((rc != 0)); then echo fail; return; fi
  local wall steps cpu
  wall=$(sed -n 's/.*, \([0-9.]*\) s wall.*/\1/p' "$log")
  steps=$(sed -n 's/.* \([0-9]*\) steps,.*/\1/p' "$log")
  cpu=$(awk -F': ' '/User time/ {u=$2} /System time/ {s=$2} END {printf "%.3f", u + s}' "$tf")
  echo "$wall $cpu $steps"
}
maxdiff_ug() {
  "$PY" - "$1" "$2" <<'PYEOF'
import sys, h5py, numpy as np
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
ta, tb = a["/time"][:], b["/time"][:]
if len(ta) != len(tb) or np.max(np.abs(ta - tb)) > 1e-9:
    print("time-mismatch"); sys.exit(0)
d = np.max(np.abs(a["/rack/specific_force_cm"][:] - b["/rack/specific_force_cm"][:]))
print("%.3e" % (d / 9.80665e-6))
PYEOF
}

for s in "${SCENARIOS[@]}"; do
  sc="$ROOT/scenarios/$s.yaml"
  [[ -f "$sc" ]] || { echo "no scenario $sc"; continue; }
  csv="$WORK/work_precision_$s.csv"
  echo "scenario,method,accuracy,wall_s,cpu_s,steps,error_ug" >"$csv"
  echo
  echo "## $s: error = max |f_rack_cm - f_ref| [ug], reference ${REF/:/ @ } (--set $REF_SET)${SET:+, every run --set $SET}"
  r=$(run "${s}_ref" "$sc" "${REF%%:*}" "${REF##*:}" "$REF_SET")
  [[ "$r" == fail || "$r" == timeout ]] && { echo "reference run failed ($r)"; continue; }
  echo "reference: wall/cpu/steps = $r"
  r2=$(run "${s}_ref2" "$sc" "${REF2%%:*}" "${REF2##*:}" "$REF_SET")
  if [[ "$r2" != fail && "$r2" != timeout ]]; then
    echo "second reference ${REF2/:/ @ }: wall/cpu/steps = $r2, differs from the reference by $(maxdiff_ug "$WORK/${s}_ref.h5" "$WORK/${s}_ref2.h5") ug"
  else
    echo "second reference ${REF2/:/ @ }: $r2"
  fi
  printf "%-12s %9s %9s %9s %9s %8s %13s\n" method accuracy "wall [s]" "RTF wall" "cpu [s]" steps "error [ug]"
  for m in $METHODS; do
    for acc in $TOLS; do
      tag="${s}_${m}_${acc}"
      r=$(run "$tag" "$sc" "$m" "$acc" "$SET")
      if [[ "$r" == fail || "$r" == timeout ]]; then
        printf "%-12s %9s  %s (%s)\n" "$m" "$acc" "$r" "$(grep -v '^\s*$' "$WORK/$tag.log" | tail -1 | cut -c1-100)"
        echo "$s,$m,$acc,,,,$r" >>"$csv"
        continue
      fi
      read -r wall cpu steps <<<"$r"
      e=$(maxdiff_ug "$WORK/${s}_ref.h5" "$WORK/$tag.h5")
      sim=$("$PY" -c "import h5py; t = h5py.File('$WORK/$tag.h5', 'r')['/time'][:]; print(t[-1])")
      printf "%-12s %9s %9s %9.0f %9s %8s %13s\n" "$m" "$acc" "$wall" "$(awk -v s="$sim" -v w="$wall" 'BEGIN {print s / w}')" "$cpu" "$steps" "$e"
      echo "$s,$m,$acc,$wall,$cpu,$steps,$e" >>"$csv"
    done
  done
  echo "csv: $csv"
done
echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
