#!/usr/bin/env bash
# Whole `arisim run`s driven by many station sines: baseline_passive.yaml with
# its sine replaced by N sines over 0.05-10 Hz (benchmarks/make_many_sines.py),
# full model (its defaults) and --model linearized, 100 s.  With BEFORE_BIN set
# the same runs are made with that binary too (interleaved, one round each), and
# the outputs compared: the largest |after - before| of /rack/specific_force_cm
# over the run, against the largest |before|.
#
# usage: benchmarks/many_sines.sh [N ...]          (default: 10 100 1000)
# environment:
#   ARISIM_BIN  the arisim binary (default: build/arisim)
#   BEFORE_BIN  an arisim binary to compare with (optional)
#   WORK        folder for scenarios and outputs (default: a new /tmp/arisim_sines.XXXX)
#   PY          Python with PyYAML, numpy and h5py (default /usr/bin/python3)
# "wall" is what arisim prints; "cpu" is user + sys of the process (/usr/bin/time).
set -u -o pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ARISIM_BIN="${ARISIM_BIN:-$ROOT/build/arisim}"
BEFORE_BIN="${BEFORE_BIN:-}"
PY="${PY:-/usr/bin/python3}"
WORK="${WORK:-$(mktemp -d /tmp/arisim_sines.XXXX)}"
mkdir -p "$WORK"
NS=("$@")
((${#NS[@]})) || NS=(10 100 1000)
[[ -x "$ARISIM_BIN" ]] || { echo "no arisim binary at $ARISIM_BIN" >&2; exit 1; }
[[ -z "$BEFORE_BIN" || -x "$BEFORE_BIN" ]] || { echo "no arisim binary at BEFORE_BIN=$BEFORE_BIN" >&2; exit 1; }
[[ -x /usr/bin/time ]] || { echo "/usr/bin/time is missing (apt-get install time)" >&2; exit 1; }

echo "machine: $(nproc) cores, $(uname -srm); date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
echo "after: $ARISIM_BIN${BEFORE_BIN:+; before: $BEFORE_BIN}; work folder: $WORK"

# One timed run: prints "wall cpu steps".
timed_run() {
  local bin=$1; shift
  local log="$WORK/run.log" tlog="$WORK/time.log"
  /usr/bin/time -v -o "$tlog" "$bin" run "$@" --no-progress >"$log" 2>&1 || {
    echo "run failed: $bin run $*" >&2; cat "$log" >&2; return 1; }
  local wall steps cpu
  wall=$(grep -oE '[0-9.]+ s wall' "$log" | grep -oE '^[0-9.]+' | tail -1)
  steps=$(grep -oE '[0-9]+ steps' "$log" | grep -oE '^[0-9]+' | tail -1)
  cpu=$(awk -F': ' '/User time/ {u=$2} /System time/ {s=$2} END {printf "%.2f", u+s}' "$tlog")
  echo "${wall:-?} $cpu ${steps:--}"
}

compare() {  # largest |a - b| of /rack/specific_force_cm [ug] and of |b|
  "$PY" - "$1" "$2" <<'PYEOF'
import sys, h5py, numpy as np
with h5py.File(sys.argv[1]) as a, h5py.File(sys.argv[2]) as b:
    x, y = a["rack/specific_force_cm"][()], b["rack/specific_force_cm"][()]
print(f"{np.abs(x - y).max() / 9.80665e-6:.3g} {np.abs(y).max() / 9.80665e-6:.3g}")
PYEOF
}

printf "%-6s %-11s %-7s %9s %8s %8s   %s\n" N model binary wall_s cpu_s steps "max|after-before| / max|before| [ug]"
for n in "${NS[@]}"; do
  sc="$WORK/many_sines_$n.yaml"
  "$PY" "$ROOT/benchmarks/make_many_sines.py" "$n" "$sc" || exit 1
  for model in full linearized; do
    opt=()
    [[ $model == linearized ]] && opt=(--model linearized)
    if [[ -n "$BEFORE_BIN" ]]; then
      r=$(timed_run "$BEFORE_BIN" "$sc" "${opt[@]}" -o "$WORK/before_${n}_$model.h5") || exit 1
      printf "%-6s %-11s %-7s %9s %8s %8s\n" "$n" "$model" before $r
    fi
    r=$(timed_run "$ARISIM_BIN" "$sc" "${opt[@]}" -o "$WORK/after_${n}_$model.h5") || exit 1
    cmp=""
    [[ -n "$BEFORE_BIN" ]] && cmp=$(compare "$WORK/after_${n}_$model.h5" "$WORK/before_${n}_$model.h5")
    printf "%-6s %-11s %-7s %9s %8s %8s   %s\n" "$n" "$model" after $r "$cmp"
  done
  echo "  (load $(cut -d' ' -f1-3 /proc/loadavg))"
done
