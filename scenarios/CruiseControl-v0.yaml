# Cruise control (thesis CC): reach and hold a target velocity that changes at random; the
# steering is fixed at 0. Starts at the west end of the 2.6 km south straight.
name: CruiseControl-v0
network: long_straights
controls: throttle
observation: cruise_control
reward: cruise_control
spawn:
  mode: road_start
  lane: south_1
  offset: 5.0
  min_length: 1600.0      # 280 steps at 200 km/h cover 1,556 m [m]
time_limit: 280
max_offset: .inf          # no lane-offset limit (steering fixed)
target_speed:
  range: [20.0, 130.0]    # [km/h]
  interval: [40, 120]     # steps between changes
  stop_before_road_end: 300.0   # target 0 within 300 m of the straight's end [m]
