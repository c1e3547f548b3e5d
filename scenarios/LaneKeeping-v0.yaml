# Lane keeping (thesis LK): steer at a throttle the agent does not control.
name: LaneKeeping-v0
network: highway_eight
controls: steer
observation: lane_keeping
reward: lane_keeping
spawn:
  mode: road
  lane: bridge_1          # the middle lane of the forward direction
  count: 6                # spread evenly over one lap
time_limit: 3000
max_offset: 1.62          # [m]
throttle:
  range: [0.1, 0.5]
  interval: [30, 120]     # steps
  speed_limit: 90.0       # throttle cut above [km/h]
