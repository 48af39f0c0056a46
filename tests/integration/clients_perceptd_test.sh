#!/bin/sh
# The clients against the real perceptd --sim on loopback: percept-cat over
# the Protobuf and text wires and over UDP, with a kinds filter, and the
# Python client, each get the frames they asked for; percept-cat's summary
# counts them and its latency from t_sent_us is small on loopback.
# Usage: clients_perceptd_test.sh PERCEPTD PERCEPT_CAT PERCEPT_CLIENT_PY MODELS_DIR [PORT_BASE [PYTHON3 [SANITIZER]]]
# Under a sanitizer (SANITIZER "thread" or "address") rendering and detection
# are 10 to 100 times slower: perceptd renders small plain images without the
# detector, so that frames still come at 30 a second.
set -eu
perceptd="$1"
cat="$2"
python_client="$3"
models="$4"
base="${5:-25510}"
python="${6:-python3}"  # one with python3-protobuf
light=""
[ -n "${7:-}" ] && light="--set capture.width_px=160 --set capture.height_px=120 --set vision.enabled=false
  --set sim.render.noise=false --set sim.render.vignetting=false --set sim.render.motion_blur=false"
proto_port=$base
text_port=$((base + 1))
udp_port=$((base + 2))
tmp=$(mktemp -d)
"$perceptd" --sim --duration 20 --set vision.models_dir="$models" --set net.proto_port=$proto_port \
  --set net.text_port=$text_port --set net.udp_port=$udp_port $light 2> "$tmp/log" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true; rm -rf "$tmp"' EXIT
for i in $(seq 200); do grep -q " ready " "$tmp/log" && break; sleep 0.05; done
grep -q " ready " "$tmp/log" || { echo "perceptd not ready after 10 s"; cat "$tmp/log"; exit 1; }

fail() { echo "clients test: $*"; for f in "$tmp"/*.err; do echo "== $f"; cat "$f"; done; exit 1; }

"$cat" "127.0.0.1:$proto_port" --format json --count 30 --duration 10 > "$tmp/proto.jsonl" 2> "$tmp/proto.err"
[ "$(grep -c '^{' "$tmp/proto.jsonl")" -eq 30 ] || fail "proto: not 30 JSON lines"
grep -q "frames=30 " "$tmp/proto.err" || fail "proto: no frames=30 in the summary"
awk '/latency_from_sent_ms/ { split($4, p, "="); if (p[2] + 0 > 50) bad = 1; seen = 1 }
     END { exit !(seen && !bad) }' "$tmp/proto.err" || fail "proto: latency from t_sent_us over 50 ms at p99"

"$cat" "127.0.0.1:$text_port" --wire text --count 30 --duration 10 > "$tmp/text.txt" 2> "$tmp/text.err"
[ "$(grep -c '^(frame ' "$tmp/text.txt")" -eq 30 ] || fail "text: not 30 frame lines"

"$cat" "127.0.0.1:$proto_port" --format json --kinds ball --count 30 --duration 10 > "$tmp/ball.jsonl" 2> "$tmp/ball.err"
python3 - "$tmp/ball.jsonl" <<'PY' || fail "kinds: an object that is not a ball"
import json, sys
for line in open(sys.argv[1]):
    for o in json.loads(line).get("objects", []):
        assert o.get("kind") == "BALL", o
PY

"$cat" "127.0.0.1:$udp_port" --udp 0 --format table --count 10 --duration 10 > "$tmp/udp.txt" 2> "$tmp/udp.err"
grep -q "frames=10 " "$tmp/udp.err" || fail "udp: no frames=10 in the summary"

"$python" "$python_client" 127.0.0.1 --port "$proto_port" --count 5 > "$tmp/py.txt" 2> "$tmp/py.err"
[ "$(grep -c 'frame_number' "$tmp/py.txt")" -eq 5 ] || fail "python: not 5 frames"
echo "clients against perceptd test passed"
