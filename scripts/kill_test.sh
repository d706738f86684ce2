#!/usr/bin/env bash
# SIGKILL at random moments, counted: the output-integrity guarantees of
# `arisim run` (docs/validation.md, "Output integrity").
#   scripts/kill_test.sh [KILLS [DURATION_S]]     (defaults 200 and 300)
# Each kill: baseline_passive for DURATION_S s at 100 Hz, over an existing
# complete target, with chunk 16 or the default 1024, with or without
# checkpoints every 5 s; SIGKILL after a random 0.05 s to 1.1 x the wall time
# of the same run uninterrupted (measured first, so the kills span the run on
# an idle machine and on a loaded one alike).  Then:
#  * the target must be the old file, byte for byte (or the new one, complete,
#    if the run ended before the kill);
#  * a copy of the working file FILE.partial is repaired (arisim repair) and
#    must open in h5py with every dataset the same number of rows, all finite;
#  * with a checkpoint, `arisim run --resume` on the working file must either
#    exit 0 with every dataset bit-identical to the uninterrupted run, or exit 2
#    with the working file unchanged.
# Needs build/arisim (or ARISIM_BIN) and a python3 with h5py and numpy (Debian's /usr/bin/python3).
set -euo pipefail
cd "$(dirname "$0")/.."
KILLS=${1:-200}
DUR=${2:-300}
BIN=${ARISIM_BIN:-$PWD/build/arisim}  # ARISIM_BIN: another build of it
SCEN=$PWD/scenarios/baseline_passive.yaml
PY=""
for p in /usr/bin/python3 python3; do
  if "$p" -c "import h5py, numpy" 2>/dev/null; then PY=$p; break; fi
done
[ -n "$PY" ] || { echo "kill_test: no python3 with h5py and numpy"; exit 2; }
WORK=$(mktemp -d /tmp/arisim_kill_XXXXXX)
KEEP=${KEEP:-$PWD/build/kill-test-failures}  # the files of a failed check are copied here
trap 'rm -rf "$WORK"' EXIT

# every dataset of A, B equal (bit for bit), or every dataset of A the same rows, finite
cat > "$WORK/check.py" <<'PY'
import sys, h5py, numpy as np
def sets(f):
    out = {}
    f.visititems(lambda n, o: out.__setitem__(n, o[()]) if isinstance(o, h5py.Dataset) else None)
    return out
mode, a = sys.argv[1], sys.argv[2]
with h5py.File(a, "r") as fa:
    da = sets(fa)
    if mode == "rows":
        # no series yet (killed right after creation) is consistent too
        rows = {v.shape[0] for v in da.values()}
        finite = all(np.all(np.isfinite(v)) for v in da.values())
        if len(rows) > 1 or not finite: print(f"  rows {sorted(rows)}, all finite {finite}")
        sys.exit(0 if len(rows) <= 1 and finite else 1)
    with h5py.File(sys.argv[3], "r") as fb:
        db = sets(fb)
        if mode == "diff":  # where A and B differ
            for k in sorted(set(da) | set(db)):
                if k not in da or k not in db: print(f"  {k}: only in one"); continue
                x, y = da[k], db[k]
                if x.shape != y.shape: print(f"  {k}: shape {x.shape} vs {y.shape}"); continue
                bad = np.nonzero(np.any((x != y).reshape(x.shape[0], -1), axis=1))[0] if x.ndim else []
                if len(bad): print(f"  {k}: {len(bad)} rows differ, first {bad[0]}, last {bad[-1]} of {x.shape[0]}")
            sys.exit(0)
        ok = da.keys() == db.keys() and all(da[k].tobytes() == db[k].tobytes() for k in da)
        sys.exit(0 if ok else 1)
PY

declare -A REF WALL
for chunk in 16 1024; do
  for ck in 0 5; do
    ref="$WORK/ref_${chunk}_${ck}.h5"
    args=(run "$SCEN" --duration "$DUR" --no-progress --set output.chunk=$chunk -o "$ref")
    [ "$ck" = 0 ] || args+=(--checkpoint-interval "$ck")
    t0=$(date +%s.%N)
    "$BIN" "${args[@]}" >/dev/null
    WALL[${chunk}_${ck}]=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
    REF[${chunk}_${ck}]=$ref
  done
done
echo "uninterrupted wall times [s]: chunk 16 ${WALL[16_0]} / ${WALL[16_5]}, chunk 1024 ${WALL[1024_0]} / ${WALL[1024_5]} (checkpoints off / 5 s)"
"$BIN" run "$SCEN" --duration 1 --no-progress -o "$WORK/old.h5" >/dev/null

n_target_old=0 n_target_new=0 n_target_bad=0
n_work=0 n_repair_ok=0 n_repair_bad=0
n_ckpt=0 n_resume_same=0 n_resume_refused=0 n_resume_bad=0
for ((i = 1; i <= KILLS; i++)); do
  chunk=$(( RANDOM % 2 ? 16 : 1024 )); ck=$(( RANDOM % 2 ? 5 : 0 ))
  delay=$(awk -v r=$RANDOM -v w="${WALL[${chunk}_${ck}]}" 'BEGIN { printf "%.3f", 0.05 + (1.1 * w - 0.05) * r / 32767 }')
  out="$WORK/out.h5"
  rm -f "$out" "$out".partial "$out".partial.tmp "$out".ckpt "$out".ckpt.tmp "$out".lock
  cp "$WORK/old.h5" "$out"
  args=(run "$SCEN" --duration "$DUR" --no-progress --set output.chunk=$chunk -o "$out")
  [ "$ck" = 0 ] || args+=(--checkpoint-interval "$ck")
  "$BIN" "${args[@]}" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  if cmp -s "$out" "$WORK/old.h5"; then n_target_old=$((n_target_old + 1))
  elif "$PY" "$WORK/check.py" same "$out" "${REF[${chunk}_${ck}]}"; then n_target_new=$((n_target_new + 1))
  else n_target_bad=$((n_target_bad + 1)); echo "kill $i: target neither old nor complete"; fi
  [ -e "$out.partial" ] || continue
  n_work=$((n_work + 1))
  cp "$out.partial" "$WORK/copy.h5.partial"
  if "$BIN" repair "$WORK/copy.h5" >"$WORK/repair.txt" 2>&1 && "$PY" "$WORK/check.py" rows "$WORK/copy.h5.partial"; then
    n_repair_ok=$((n_repair_ok + 1))
  else
    n_repair_bad=$((n_repair_bad + 1))
    echo "kill $i: repair failed (chunk $chunk, ckpt $ck, $delay s): $(tail -c 300 "$WORK/repair.txt"); kept in $KEEP/kill_$i"
    mkdir -p "$KEEP/kill_$i" && cp "$out.partial" "$KEEP/kill_$i/"
  fi
  rm -f "$WORK/copy.h5.partial"
  [ -e "$out.ckpt" ] || continue
  n_ckpt=$((n_ckpt + 1))
  cp "$out.partial" "$WORK/before.partial"; cp "$out.ckpt" "$WORK/before.ckpt"
  if "$BIN" run --resume "$out" --no-progress >/dev/null 2>&1; then
    if "$PY" "$WORK/check.py" same "$out" "${REF[${chunk}_${ck}]}"; then n_resume_same=$((n_resume_same + 1))
    else
      n_resume_bad=$((n_resume_bad + 1))
      echo "kill $i: resumed file differs from the uninterrupted run (chunk $chunk, ckpt $ck, $delay s); kept in $KEEP/kill_$i"
      mkdir -p "$KEEP/kill_$i" && cp "$WORK/before.partial" "$WORK/before.ckpt" "$out" "$KEEP/kill_$i/"
      "$PY" "$WORK/check.py" diff "$out" "${REF[${chunk}_${ck}]}" || true
    fi
  elif cmp -s "$out.partial" "$WORK/before.partial"; then n_resume_refused=$((n_resume_refused + 1))
  else n_resume_bad=$((n_resume_bad + 1)); echo "kill $i: refused resume changed the working file"; fi
done
echo "kills: $KILLS (baseline_passive, $DUR s, chunk 16/1024, checkpoints off/5 s, SIGKILL after 0.05 s to 1.1 x the uninterrupted wall time)"
echo "target: old $n_target_old, complete new $n_target_new, other $n_target_bad"
echo "working files: $n_work; repaired and consistent $n_repair_ok, not $n_repair_bad"
echo "with a checkpoint: $n_ckpt; resumed bit-identical $n_resume_same, refused unchanged $n_resume_refused, bad $n_resume_bad"
[ $((n_target_bad + n_repair_bad + n_resume_bad)) -eq 0 ]
