#!/bin/sh
# percept-link as a user meets it, against the firmware in percept-avrsim:
# readings in cm, the head set from the command line, counters at exit.
set -eu
link_tool="$1"
avrsim="$2"
tmp=$(mktemp -d)
port="$tmp/port"
trap 'kill "$sim" 2>/dev/null || true; rm -rf "$tmp"' EXIT

"$link_tool" --help | grep -q -- "--port"
if "$link_tool" 2>"$tmp/err"; then echo "ran without a port"; exit 1; fi
grep -q "no port" "$tmp/err"

mkfifo "$tmp/cmd"
"$avrsim" --set pty.link="$port" < "$tmp/cmd" > "$tmp/sim.log" 2>&1 &
sim=$!
exec 3> "$tmp/cmd"
echo "ir all 30" >&3
for i in $(seq 50); do [ -e "$port" ] && break; sleep 0.1; done
"$link_tool" --port "$port" --head 10,5 --rate 50 --duration 1.5 < /dev/null > "$tmp/out"
echo quit >&3
exec 3>&-
wait "$sim"
# Readings: time, five ranges near 30 cm, pulses 1600 1550 once the head moved.
awk 'NF >= 8 && $8 == 1550 && $7 == 1600 { ok = 1; for (i = 2; i <= 6; i++) if ($i < 27 || $i > 33) ok = 0; if (ok) n++ }
     END { if (n < 10) { print "only " n " good readings"; exit 1 } }' "$tmp/out"
grep -q "^stats connected=1 configured=1" "$tmp/out"
echo "percept-link smoke test passed"
