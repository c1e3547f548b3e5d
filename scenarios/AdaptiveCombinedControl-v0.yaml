# Adaptive combined control (thesis CBA): combined control with a front vehicle that appears
# and disappears at random, at a random distance, and changes its speed.
name: AdaptiveCombinedControl-v0
network: highway_eight
controls: throttle_steer
observation: adaptive_combined
reward: adaptive_combined_control
spawn:
  mode: road
  lane: bridge_1
  count: 6
time_limit: 3000
max_offset: 1.62
target_speed:
  range: [30.0, 90.0]
  interval: [100, 400]
front_vehicle:
  start_probability: 0.5
  appear_rate: 0.03                # appearances per second while absent [1/s]
  lifetime_range: [15.0, 60.0]     # [s]
  distance_range: [15.0, 70.0]     # [m]
  speed_range: [20.0, 90.0]        # [km/h]
  speed_change_interval: [3.0, 12.0]
