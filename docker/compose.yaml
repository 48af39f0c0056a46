# Two robots' perception services and a client, on one host.
#   docker compose -f docker/compose.yaml up
# The client service is in the "client" profile: its program, percept-cat,
# arrives with the clients issue; start it then with --profile client.
services:
  robot1:
    build: {context: .., dockerfile: docker/Dockerfile}
    image: percept
    command: ["--set", "robot.id=1"]
    restart: unless-stopped
  robot2:
    image: percept
    depends_on: [robot1]   # robot1 builds the shared image
    command: ["--set", "robot.id=2"]
    restart: unless-stopped
  client:
    image: percept
    profiles: [client]
    depends_on: [robot1, robot2]
    entrypoint: ["percept-cat", "robot1", "robot2"]
