#!/bin/sh
# Figs. 18-22 analogues of the thesis (Sec. 8.3): the baseline heavy rack on the
# ARIS closed loop (thesis rigid-rack plant + linear ARIS controller), from
# `arisim freqresp --closed-loop`, drawn by `arisim plot` (python/arisim/plot.py).
# Usage (from the repository root, after the build): sh scripts/make_closed_loop_figures.sh [SCENARIO]
set -e
SC=${1:-scenarios/baseline_aris.yaml}
BIN=${ARISIM:-build/arisim}
OUT=${OUT:-docs/figures}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fr() {  # input output file
  "$BIN" freqresp "$SC" --closed-loop --input "$1" --output "$2" --units thesis --fmin 1e-3 --fmax 10 --points 400 \
    --json > "$T/$3.json" 2>/dev/null
}
for a in x y z; do
  fr station.accel.$a rack.accel.x acc_$a
  fr station.angaccel.$a rack.accel.x ang_$a
  fr rack.force.$a rack.accel.x f_$a
done
"$BIN" plot --magnitude-only -o "$OUT" --name fig18_closed_loop_station_accel_to_rack_x \
  --title "Fig. 18 analogue: station translational accel -> rack CM x accel (ARIS closed loop)" \
  "$T/acc_x.json:x input" "$T/acc_y.json:y input" "$T/acc_z.json:z input"
"$BIN" plot --phase-only -o "$OUT" --name fig19_closed_loop_station_accel_to_rack_x_phase \
  --title "Fig. 19 analogue: phase, station translational accel -> rack CM x accel" \
  "$T/acc_x.json:x input" "$T/acc_y.json:y input" "$T/acc_z.json:z input"
"$BIN" plot --magnitude-only -o "$OUT" --name fig20_closed_loop_station_angaccel_to_rack_x \
  --title "Fig. 20 analogue: station angular accel -> rack CM x accel [(ft/s^2)/(rad/s^2)]" \
  "$T/ang_x.json:about x" "$T/ang_y.json:about y" "$T/ang_z.json:about z"
"$BIN" plot --phase-only -o "$OUT" --name fig21_closed_loop_station_angaccel_to_rack_x_phase \
  --title "Fig. 21 analogue: phase, station angular accel -> rack CM x accel" \
  "$T/ang_x.json:about x" "$T/ang_y.json:about y" "$T/ang_z.json:about z"
"$BIN" plot --magnitude-only -o "$OUT" --name fig22_closed_loop_force_to_rack_x_thesis_units \
  --title "Fig. 22 analogue: onboard force at r_p -> rack CM x accel [(ft/s^2)/lbf]" \
  --hline "-34.79:20 log10(1/M_R) = -34.8 dB" \
  "$T/f_x.json:x force" "$T/f_y.json:y force" "$T/f_z.json:z force"
