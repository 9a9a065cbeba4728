# The built-in simulated swarm (what `nanoswarm` starts with no roster): four Crazyflies on
# channel 80 at 2 Mbit/s, addresses E7E7E7E701..04, mocap rigid bodies 1..4, in a 0.6 m grid.
# Crazyswarm's crazyflies.yaml format; copy and edit it for a real swarm (`--roster FILE`).
crazyflies:
  - id: 1
    channel: 80
    initialPosition: [0.0, 0.0, 0.0]
    type: default
  - id: 2
    channel: 80
    initialPosition: [0.6, 0.0, 0.0]
    type: default
  - id: 3
    channel: 80
    initialPosition: [0.0, 0.6, 0.0]
    type: default
  - id: 4
    channel: 80
    initialPosition: [0.6, 0.6, 0.0]
    type: default
