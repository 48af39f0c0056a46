#!/bin/sh
# Two robots on one machine: two perceptd --sim, each with its own robot.id
# and its own scenario of the same field (sim/scenarios/team_robot*.yaml: the
# ball still at (-50, 0)), on free ports, and percept-team connected to both.
# Each perceptd's frames carry its robot's scenario pose as field_pose; the
# team view names both robots, puts the ball both see within tol_cm of where
# the scenarios put it, and each robot, seen by the other, within
# robot_tol_cm of its pose and named as that robot.
# Usage: team_perceptd_test.sh PERCEPTD PERCEPT_TEAM PERCEPT_CAT MODELS_DIR SCENARIOS_DIR [PYTHON3]
set -eu
perceptd="$1"
team="$2"
cat="$3"
models="$4"
scenarios="$5"
python="${6:-python3}"
tol_cm=5
robot_tol_cm=15
tmp=$(mktemp -d)
pids=""
trap 'for p in $pids; do kill "$p" 2>/dev/null || true; done; rm -rf "$tmp"' EXIT

fail() { echo "team test: $*"; for f in "$tmp"/*.log "$tmp"/*.err; do [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }; done; exit 1; }

for id in 1 2; do
  "$perceptd" --sim="$scenarios/team_robot$id.yaml" --duration 40 --set robot.id=$id --set sim.seed=$id \
    --set vision.models_dir="$models" --set net.proto_port=0 --set net.text_port=0 --set net.udp_port=0 \
    2> "$tmp/robot$id.log" &
  pids="$pids $!"
done
for id in 1 2; do
  for i in $(seq 300); do grep -q " ready " "$tmp/robot$id.log" && break; sleep 0.05; done
  grep -q " ready " "$tmp/robot$id.log" || fail "robot $id: perceptd not ready after 15 s"
done
port() { sed -n 's/.* listening proto_port=\([0-9]*\) .*/\1/p' "$tmp/robot$1.log" | head -1; }
port1=$(port 1)
port2=$(port 2)
[ -n "$port1" ] && [ -n "$port2" ] && [ "$port1" != "$port2" ] || fail "no distinct proto ports in the logs"

# Each robot's frames: its robot_id and its scenario's pose.
check_pose() {
  "$cat" "127.0.0.1:$2" --format json --count 5 --duration 10 > "$tmp/frames$1.jsonl" 2> "$tmp/cat$1.err" ||
    fail "robot $1: percept-cat failed"
  "$python" - "$tmp/frames$1.jsonl" "$1" "$3" "$4" "$5" <<'PY' || fail "robot $1: field_pose is not the scenario's"
import json, sys
path, robot, x, y, heading = sys.argv[1], int(sys.argv[2]), *map(float, sys.argv[3:])
frames = [json.loads(line) for line in open(path)]
assert len(frames) == 5, len(frames)
for f in frames:
    assert f["robot_id"] == robot, f["robot_id"]
    p = f["field_pose"]
    assert abs(p["x_cm"] - x) < 0.01 and abs(p["y_cm"] - y) < 0.01 and abs(p["heading_deg"] - heading) < 0.01, p
PY
}
check_pose 1 "$port1" -120 -20 10   # sim/scenarios/team_robot1.yaml
check_pose 2 "$port2" 0 60 -125     # sim/scenarios/team_robot2.yaml

"$team" "127.0.0.1:$port1" "127.0.0.1:$port2" --format json --interval 0.5 --count 10 --duration 20 \
  > "$tmp/team.jsonl" 2> "$tmp/team.err" || fail "percept-team failed"
"$python" - "$tmp/team.jsonl" "$tol_cm" "$robot_tol_cm" <<'PY' || fail "the team view is wrong"
import json, math, sys
views = [json.loads(line) for line in open(sys.argv[1])]
tol, robot_tol = float(sys.argv[2]), float(sys.argv[3])
assert len(views) == 10, f"{len(views)} views, not 10"
last = views[-1]
assert sorted(r["robot_id"] for r in last["robots"]) == [1, 2], last["robots"]
assert all("field_pose" in r for r in last["robots"]), last["robots"]
truth = {"ball": (-50, 0), 1: (-120, -20), 2: (0, 60)}  # sim/scenarios/team_robot*.yaml
def off(m, key):
    return math.hypot(m["x_cm"] - truth[key][0], m["y_cm"] - truth[key][1])
both, named = 0, {1: 0, 2: 0}
for v in views:
    for m in v["merged"]:
        seen_by = sorted(s["robot_id"] for s in m["seen_by"])
        if m["thing"] == "ball" and seen_by == [1, 2]:
            both += 1
            assert off(m, "ball") <= tol, f"view {v['view']}: merged ball {off(m, 'ball'):.1f} cm from the truth: {m}"
        if m["thing"] == "robot" and m.get("robot_id") in named:
            named[m["robot_id"]] += 1
            assert off(m, m["robot_id"]) <= robot_tol, f"view {v['view']}: robot {off(m, m['robot_id']):.1f} cm off: {m}"
    print(f"view {v['view']}: " + "; ".join(f"{m['thing']} {m.get('robot_id', '')} at ({m['x_cm']}, {m['y_cm']})"
                                          for m in v["merged"]))
assert both >= 3, f"only {both} of 10 views merged a ball both robots saw"
assert min(named.values()) >= 3, f"views naming each robot where it stands: {named}"
PY
echo "team against two perceptd test passed"
