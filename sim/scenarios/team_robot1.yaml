# Two robots on one field, one ball (docker/compose.yaml, the percept-team
# integration test): this is robot 1's side. Robot 2's scenario
# (team_robot2.yaml) is the same field seen from robot 2. The ball and the
# robots stand still, so the ball's field position is known: (-50, 0).
# Robot 1 sees it 72.8 cm away at 5.9 deg left, and robot 2 at 144 cm, 23.7 deg left.
duration_s: 3600
lux: 780
self: {x: -120, y: -20, heading: 10, tilt: 20}
ball: {x: -50, y: 0}
robots:
  - {team: yellow, id: 2, x: 0, y: 60, heading: -125}
obstacles: []
