# Two robots on one field, one ball: robot 2's side (see team_robot1.yaml).
# Robot 2 sees the ball at (-50, 0) 78.1 cm away at 4.8 deg right, and
# robot 1 at 144 cm, 21.3 deg right.
duration_s: 3600
lux: 780
self: {x: 0, y: 60, heading: -125, tilt: 20}
ball: {x: -50, y: 0}
robots:
  - {team: yellow, id: 1, x: -120, y: -20, heading: 10}
obstacles: []
