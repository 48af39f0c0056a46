#!/bin/sh
# Free space in perceptd --sim, end to end: with the shipped floor model the
# text frames carry a 7x8 grid, some of it free and some occupied, with the
# suggested motion, and percept-cat --format grid draws it; a missing model
# stops perceptd at start with a clear error; --capture-floor captures a
# model from the first images, saves it where free_space.model says and then
# judges the floor with it.
# Usage: perceptd_free_space_test.sh PERCEPTD PERCEPT_CAT MODELS_DIR [PORT_BASE [SANITIZER]]
# Under a sanitizer only the capture path runs, on small plain images.
set -eu
perceptd="$1"
cat="$2"
models="$3"
base="${4:-25610}"
sanitizer="${5:-}"
tmp=$(mktemp -d)
pid=""
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT
fail() { echo "free space test: $*"; cat "$tmp"/*.log 2>/dev/null | tail -40; exit 1; }
net="--set net.proto_port=$base --set net.text_port=$((base + 1)) --set net.udp_port=$((base + 2))"

# A missing model: perceptd refuses to start and says what to do.
if "$perceptd" --sim --duration 1 --set vision.models_dir="$models" --set free_space.enabled=true \
     --set free_space.model="$tmp/none.percept" $net 2> "$tmp/missing.log"; then
  fail "perceptd started without its floor model"
fi
grep -q "cannot open '$tmp/none.percept'" "$tmp/missing.log" || fail "no clear error for the missing model"
grep -q -- "--capture-floor" "$tmp/missing.log" || fail "the error does not say how to make a model"

wait_ready() {
  for i in $(seq 400); do grep -q " ready " "$1" && return 0; sleep 0.05; done
  fail "perceptd not ready after 20 s"
}

if [ -z "$sanitizer" ]; then
  "$perceptd" --sim --duration 15 --set vision.models_dir="$models" --set free_space.enabled=true $net 2> "$tmp/run.log" &
  pid=$!
  wait_ready "$tmp/run.log"
  "$cat" "127.0.0.1:$((base + 1))" --wire text --free-space --count 20 --duration 10 > "$tmp/frames.txt" 2> "$tmp/cat.log"
  [ "$(grep -c '(free_space 7 8 80 68 ' "$tmp/frames.txt")" -eq 20 ] || fail "not 20 frames with a 7x8 grid"
  grep -q '(motion ' "$tmp/frames.txt" || fail "no suggested motion"
  grep -o '(free_space 7 8 80 68 [^)]*)' "$tmp/frames.txt" | tr -d '"' | awk '
      { for (i = 6; i <= NF; i++) { n = split($i, c, ""); for (k = 1; k <= n; k++) cells[c[k]]++ } }
      END { if (cells["1"] < 100 || cells["0"] < 20) { print "free", cells["1"], "occupied", cells["0"]; exit 1 } }' \
    || fail "the grids are not part free, part occupied"
  "$cat" "127.0.0.1:$((base + 1))" --wire text --format grid --count 2 --duration 10 > "$tmp/grid.txt" 2> "$tmp/cat2.log"
  [ "$(grep -c '^|.\{8\}|$' "$tmp/grid.txt")" -ge 14 ] || fail "percept-cat --format grid drew no 7x8 grid"
  kill "$pid"; wait "$pid" 2>/dev/null || true; pid=""
  light=""
else
  light="--set capture.width_px=160 --set capture.height_px=120 --set vision.enabled=false
    --set sim.render.noise=false --set sim.render.vignetting=false --set sim.render.motion_blur=false"
fi

# --capture-floor: a model from the first 10 images, saved, then used.
"$perceptd" --sim --capture-floor --duration 15 --set vision.models_dir="$models" \
  --set free_space.model="$tmp/captured.percept" $net $light 2> "$tmp/capture.log" &
pid=$!
wait_ready "$tmp/capture.log"
"$cat" "127.0.0.1:$((base + 1))" --wire text --free-space --count 40 --duration 12 > "$tmp/after.txt" 2> "$tmp/cat3.log"
grep -q "free_space captured tilt_deg=" "$tmp/capture.log" || fail "no capture logged"
grep -q "free_space saved $tmp/captured.percept" "$tmp/capture.log" || fail "the captured model was not saved"
[ -s "$tmp/captured.percept" ] || fail "no model file"
tail -5 "$tmp/after.txt" | grep -q '"[01]' || fail "after the capture, no cell was judged"
echo "perceptd free space test passed"
