# Multi-agent adaptive combined control: N learning cars (1-16) in the three lanes of the
# highway among SUMO background traffic; each car as in AdaptiveCombinedControl-v0 (throttle
# and steering, its own random target velocity, the vehicle ahead in its lane is whatever
# is there: traffic or another learning car).
name: MultiAgentAdaptiveCombinedControl-v0
network: highway_eight
controls: throttle_steer
observation: adaptive_combined
reward: adaptive_combined_control
spawn:
  mode: road
  lane: bridge_1
  count: 48                # evenly over the 3.5 km lap, point i on lane i mod 3
  lanes: all
time_limit: 3000
max_offset: 1.62
target_speed:
  range: [30.0, 90.0]
  interval: [100, 400]
traffic:
  density: 2.0             # SUMO traffic over the whole map [veh/km/lane]
agents:
  max_agents: 16
  min_gap: 20.0            # cars' centres at least this far apart at the start [m]
