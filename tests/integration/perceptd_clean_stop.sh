#!/bin/sh
# Ctrl-C at a terminal sends SIGINT to the whole foreground process group:
# perceptd --sim must then stop in order (the link before the simulated
# firmware, which runs in a process group of its own) and log no warning
# or error on the way out.
set -eu
perceptd="$1"
models="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
setsid "$perceptd" --sim --set vision.models_dir="$models" --set net.proto_port=0 --set net.text_port=0 \
  --set net.udp_port=0 2> "$tmp/log" &
pid=$!
for _ in $(seq 2400); do grep -q " status " "$tmp/log" && break; sleep 0.05; done  # 2 min: a sanitized start is slow
grep -q " status " "$tmp/log" || { echo "perceptd never logged a status line"; cat "$tmp/log"; exit 1; }
kill -INT "-$pid"  # the process group setsid made, as a terminal does
for _ in $(seq 800); do kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
if kill -0 "$pid" 2>/dev/null; then kill -KILL "-$pid"; echo "perceptd did not stop on SIGINT"; exit 1; fi
grep -q "stop signal=2" "$tmp/log" || { echo "no stop line"; cat "$tmp/log"; exit 1; }
grep -q " exit " "$tmp/log" || { echo "no exit line"; cat "$tmp/log"; exit 1; }
if grep -E "\] (warning|error|critical) " "$tmp/log"; then echo "a clean stop logged the lines above"; exit 1; fi
echo "perceptd stopped cleanly on SIGINT to its process group"
