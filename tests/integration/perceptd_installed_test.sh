#!/bin/sh
# perceptd installed, run from another folder: `cmake --install` to a fresh
# prefix, then the installed perceptd with its installed config on the
# simulated robot, started from /. It must find by itself the installed
# models, percept-avrsim and firmware ELF (not the build tree's), reach
# ready, log status lines with camera frames, and log no warning or error
# (simavr's notes, such as its TIMER ... UNSUPPORTED, included).
set -eu
cmake="$1"
build="$2"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; exit 1; }
for f in bin/perceptd bin/percept-avrsim share/percept/perceptd.yaml share/percept/firmware/percept-firmware.elf \
         share/percept/models/ball/cascade.xml; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done

cd /
"$prefix/bin/perceptd" --config "$prefix/share/percept/perceptd.yaml" --sim --duration 2 \
  --set log.status_interval_s=0.5 2> "$tmp/log" || { echo "perceptd failed"; cat "$tmp/log"; exit 1; }
fail() { echo "installed perceptd: $1"; cat "$tmp/log"; exit 1; }
grep -q "ready robot_id=0 camera=sim" "$tmp/log" || fail "not ready"
grep -qF "vision models_dir=\"$prefix/share/percept/models\"" "$tmp/log" || fail "not the installed models"
grep -qF "sim firmware=\"$prefix/bin/percept-avrsim\"" "$tmp/log" || fail "not the installed percept-avrsim"
n=$(grep -Ec " status uptime_s=[0-9.]+ camera=sim frames=[1-9]" "$tmp/log" || true)
[ "$n" -ge 2 ] || fail "expected >= 2 status lines with frames, got $n"
if grep -Eq "\] (warning|error|critical) |UNSUPPORTED" "$tmp/log"; then fail "warnings or errors logged"; fi
grep -q "stop reason=duration" "$tmp/log" || fail "did not stop at the end of --duration"
echo "installed perceptd test passed"
