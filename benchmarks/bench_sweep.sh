#!/usr/bin/env bash
# Parallel efficiency of `arisim sweep` (docs/performance.md): one 64-case study
# (baseline_passive, 8 rack masses x 8 umbilical damping ratios, DURATION s of
# orbit each at 20 Hz output) run four ways:
#   --jobs 1, --jobs 2 (threads), mpirun -n 1, mpirun -n 2 --oversubscribe (ranks)
# efficiency = T1 / (2 T2) for threads and for ranks; time per case = T / 64.
# Every run must give the same table (checked with h5py, wall times aside).
#
# usage: benchmarks/bench_sweep.sh
# environment: ARISIM_BIN (default build/arisim), DURATION (default 40), WORK, PY
set -u -o pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BIN="${ARISIM_BIN:-$ROOT/build/arisim}"
DURATION="${DURATION:-40}"
PY="${PY:-/usr/bin/python3}"
WORK="${WORK:-$(mktemp -d /tmp/arisim_bench_sweep.XXXX)}"
MPIRUN=(mpirun)
[ "$(id -u)" = 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cat > "$WORK/bench64.yaml" <<YAML
base: $ROOT/scenarios/baseline_passive.yaml
duration: $DURATION s
overrides:
  - output.rate=20 Hz
study:
  grid:
    racks[0].mass: [700 kg, 720 kg, 740 kg, 760 kg, 780 kg, 800 kg, 820 kg, 840 kg]
    umbilicals[0].damping_ratio: [0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04]
YAML
echo "arisim sweep benchmark: 64 cases of baseline_passive, $DURATION s each; $(nproc) cores; work in $WORK"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
timed() {  # name, command...  (wall from date; CPU = user + sys of the whole process tree, /usr/bin/time)
  local name=$1; shift
  rm -f "$WORK/$name.h5"
  local t0 t1
  t0=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$WORK/$name.cpu" "$@" "$WORK/bench64.yaml" --quiet -o "$WORK/$name.h5" \
    > "$WORK/$name.log" 2>&1 || { echo "$name failed:"; cat "$WORK/$name.log"; exit 1; }
  t1=$(date +%s.%N)
  local t cpu; t=$(echo "$t1 - $t0" | bc -l); cpu=$(awk '{print $1 + $2}' "$WORK/$name.cpu")
  printf "%-6s wall %7.2f s  %6.3f s/case   cpu %7.2f s  %6.3f s/case\n" "$name" "$t" "$(echo "$t / 64" | bc -l)" \
    "$cpu" "$(echo "$cpu / 64" | bc -l)"
  eval "T_$name=$t; C_$name=$cpu"
}
timed jobs1 "$BIN" sweep --jobs 1
timed jobs2 "$BIN" sweep --jobs 2
timed mpi1 "${MPIRUN[@]}" -n 1 "$BIN" sweep
timed mpi2 "${MPIRUN[@]}" -n 2 --oversubscribe "$BIN" sweep
printf "threads: efficiency T(jobs 1) / (2 T(jobs 2)) = %.3f\n" "$(echo "$T_jobs1 / (2 * $T_jobs2)" | bc -l)"
printf "MPI:     efficiency T(-n 1) / (2 T(-n 2))      = %.3f\n" "$(echo "$T_mpi1 / (2 * $T_mpi2)" | bc -l)"
# On a loaded machine the wall-time efficiency says more about the load than
# about arisim; the CPU ratio shows the work parallelism adds (1 = none).
printf "CPU time ratio jobs2/jobs1 = %.3f, mpi2/mpi1 = %.3f\n" "$(echo "$C_jobs2 / $C_jobs1" | bc -l)" \
  "$(echo "$C_mpi2 / $C_mpi1" | bc -l)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
"$PY" - "$WORK" <<'PY'
import sys, h5py, numpy as np
w = sys.argv[1]
def items(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and not name.endswith("wall_time_s"):
                out[name] = obj[()].tobytes() if obj.dtype.kind == "f" else list(obj[()])
        f.visititems(visit)
    return out
ref = items(w + "/jobs1.h5")
same = all(items(w + "/%s.h5" % n) == ref for n in ("jobs2", "mpi1", "mpi2"))
print("tables identical (every dataset but wall_time_s, bit for bit):", same)
PY
