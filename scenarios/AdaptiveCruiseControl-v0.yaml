# Adaptive cruise control (thesis CCA): CC plus a front vehicle that is there with some
# probability at a random distance and changes its speed at random.
name: AdaptiveCruiseControl-v0
network: long_straights
controls: throttle
observation: adaptive_cruise_control
reward: adaptive_cruise_control
spawn:
  mode: road_start
  lane: south_1
  offset: 5.0
  min_length: 1600.0
time_limit: 280
max_offset: .inf
target_speed:
  range: [20.0, 130.0]
  interval: [40, 120]
  stop_before_road_end: 300.0
front_vehicle:
  start_probability: 0.7
  distance_range: [15.0, 80.0]    # [m]
  speed_range: [10.0, 110.0]      # [km/h]
  speed_change_interval: [3.0, 10.0]   # [s]
  max_distance: 150.0
