#!/usr/bin/env bash
# The sine dwells (docs/performance.md, "Sine dwells in parallel" and "rme in periodic
# steady state"):
#   arisim rme scenarios/rme_high_gain.yaml               (135 dwells: 3 axes x 45 grid points)
#   arisim freqresp scenarios/rme_high_gain.yaml --method sine, 8 frequencies 0.01-1 Hz
# each started at the periodic steady state (the default, --steady) and the settling way
# (--no-steady), each with --jobs 1, --jobs 2 and, if this arisim has MPI, mpirun -n 2
# --oversubscribe; wall and CPU time (user + sys) of the whole process, `uptime` before
# each run, a check that every way of spreading the dwells printed the same JSON, byte
# for byte, and the largest difference between the two starts
# (benchmarks/compare_dwell_json.py: dB and relative magnitude, phase).
#
# usage: benchmarks/bench_dwells.sh [--default-only]
#   --default-only: only the command's default start (no start option: also runs an
#   arisim from before --steady was the default; compare two such runs' JSON with
#   benchmarks/compare_dwell_json.py)
# environment: ARISIM_BIN (default build/arisim), WORK (scratch folder), BENCH_MPI=0 (no mpirun rows)
set -u -o pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${ARISIM_BIN:-$ROOT/build/arisim}"
WORK="${WORK:-$(mktemp -d /tmp/arisim_bench_dwells.XXXX)}"
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
SC="$ROOT/scenarios/rme_high_gain.yaml"
declare -A CMD=(
  [rme]="rme $SC --json"
  [freqresp]="freqresp $SC --method sine --input station.accel.x --output rack.accel.x --fmin 0.01 --fmax 1 --points 8 --json"
)
WAYS=("--jobs 1" "--jobs 2")
if [ "${BENCH_MPI:-1}" != 0 ] && command -v mpirun > /dev/null && ldd "$BIN" | grep -q libmpi; then WAYS+=("mpirun -n 2"); fi
STARTS=("--steady" "--no-steady")
[ "${1:-}" = "--default-only" ] && STARTS=("")
date -u +"%Y-%m-%d %H:%M:%S UTC"; echo "arisim: $BIN ($(git -C "$ROOT" rev-parse --short HEAD 2>/dev/null))"
status=0
for c in rme freqresp; do
  for st in "${STARTS[@]}"; do
    ref=""
    for w in "${WAYS[@]}"; do
      tag="$c ${st:-default} $(echo "$w" | tr -d ' -')"
      out="$WORK/$(echo "$tag" | tr -d '-' | tr ' ' '_').json"
      if [ "$w" = "mpirun -n 2" ]; then run=(mpirun -n 2 "$BIN" ${CMD[$c]} $st --jobs 1); else run=("$BIN" ${CMD[$c]} $st $w); fi
      printf '%-34s load before: %s\n' "$tag" "$(uptime | sed 's/.*load average: //')"
      /usr/bin/time -f "%e %U %S" -o "$WORK/time" "${run[@]}" > "$out" 2> "$WORK/err" || { echo "  FAILED:"; tail -3 "$WORK/err"; status=1; continue; }
      read -r wall user sys < "$WORK/time"
      printf '  wall %8.2f s   CPU %8.2f s (user + sys of the command and its child processes: every rank under mpirun)\n' "$wall" "$(echo "$user + $sys" | bc)"
      if [ -z "$ref" ]; then ref="$out"; elif cmp -s "$ref" "$out"; then echo "  JSON identical to --jobs 1"; else echo "  JSON DIFFERS from --jobs 1"; status=1; fi
    done
  done
  if [ ${#STARTS[@]} = 2 ]; then
    echo "$c: --steady against --no-steady (--jobs 1):"
    /usr/bin/python3 "$ROOT/benchmarks/compare_dwell_json.py" "$WORK/${c}_nosteady_jobs1.json" "$WORK/${c}_steady_jobs1.json" 1e-4 | sed 's/^/  /'
  fi
done
exit $status
