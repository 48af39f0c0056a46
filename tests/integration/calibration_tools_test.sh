#!/bin/sh
# The calibration tools as a user runs them on one head tilt: percept-sim
# renders a calibration map, percept-train calibration trains on what the
# detector finds in its images, percept-eval calibration scores every method
# end to end on the map's evaluation placements (Tables 1-3); a broken CSV
# is refused naming its line.
set -eu
sim="$1" train="$2" eval="$3" models="$4" python="$5"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$sim" calibration-map --out "$tmp/map" --tilts 35 --set seed=5 2>/dev/null
"$train" calibration --placements "$tmp/map/calibration.csv" --out "$tmp/model" --set vision.models_dir="$models" \
  --set train.svr_c=10,100 --set train.svr_gamma=0.3,1 --set train.svr_folds=3 > "$tmp/train.txt" 2>/dev/null
grep -q "^wrote $tmp/model" "$tmp/train.txt" || { cat "$tmp/train.txt"; exit 1; }
grep -q "^object_class: ball" "$tmp/model/manifest.yaml"
# calibration.model is a folder inside vision.models_dir, or an absolute path.
"$eval" calibration --map "$tmp/map" --set vision.models_dir="$models" --set calibration.model="$tmp/model" \
  --json "$tmp/eval.json" > "$tmp/eval.txt" 2>/dev/null
grep -q "tilt 35 deg" "$tmp/eval.txt" || { cat "$tmp/eval.txt"; exit 1; }
# The hybrid within the issue's targets, and better than the head model alone.
"$python" - "$tmp/eval.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
d = r["detected"]
h, g = d["hybrid"], d["geometric"]
bad = []
if r["detected_evaluation"] < 30: bad.append("the detector found %d evaluation placements" % r["detected_evaluation"])
if not h["mean_abs_error_deg"] <= 0.3: bad.append("hybrid mean %.3f deg" % h["mean_abs_error_deg"])
if not h["worst_abs_error_deg"] <= 1.0: bad.append("hybrid worst %.3f deg" % h["worst_abs_error_deg"])
if not h["distance_mean_rel_error"] <= 0.02: bad.append("hybrid distance %.4f" % h["distance_mean_rel_error"])
if not h["mean_abs_error_deg"] < g["mean_abs_error_deg"]: bad.append("hybrid no better than geometric")
if set(d) != {"svr", "svr+bias", "geometric", "hybrid"}: bad.append("methods %s" % sorted(d))
if bad: sys.exit("calibration: " + "; ".join(bad))
PY
printf 'tilt_deg,angle_deg,dist_cm,box_x_px,box_y_px,box_w_px,box_h_px\n35,0,forty,1,2,3,4\n' > "$tmp/bad.csv"
if "$train" calibration --placements "$tmp/bad.csv" --out "$tmp/bad" --no-detect 2> "$tmp/bad.txt"; then
  echo "a broken CSV was accepted"; exit 1
fi
grep -q "bad.csv:2: dist_cm 'forty' is not a number" "$tmp/bad.txt" || { cat "$tmp/bad.txt"; exit 1; }
if "$train" camera --images "$tmp/map" 2> "$tmp/cam.txt"; then echo "chessboards found in no chessboards"; exit 1; fi
grep -q "at least 3 are needed" "$tmp/cam.txt" || { cat "$tmp/cam.txt"; exit 1; }
echo "calibration tools test passed"
