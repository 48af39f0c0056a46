# Two robots' perception services and the team view, on one host.
#   docker compose -f docker/compose.yaml up
# robot1 and robot2 are each perceptd --sim on the same field seen from its
# own place (share/percept/scenarios/team_robot1.yaml, team_robot2.yaml: both
# look at the ball at (-50, 0)); team is percept-team on both, printing the
# merged view every half second. percept-cat on both: --profile client.
# Each has its own robot.id, scenario and camera noise seed (sim.seed).
services:
  robot1:
    build: {context: .., dockerfile: docker/Dockerfile}
    image: percept
    command: ["--sim=/opt/percept/share/percept/scenarios/team_robot1.yaml", "--set", "robot.id=1", "--set", "sim.seed=1"]
    restart: unless-stopped
  robot2:
    image: percept
    depends_on: [robot1]   # robot1 builds the shared image
    command: ["--sim=/opt/percept/share/percept/scenarios/team_robot2.yaml", "--set", "robot.id=2", "--set", "sim.seed=2"]
    restart: unless-stopped
  team:
    image: percept
    depends_on: [robot1, robot2]
    entrypoint: ["percept-team", "robot1", "robot2"]   # reconnects until both are up
    restart: unless-stopped
  client:
    image: percept
    profiles: [client]
    depends_on: [robot1, robot2]
    entrypoint: ["percept-cat", "robot1", "robot2"]
