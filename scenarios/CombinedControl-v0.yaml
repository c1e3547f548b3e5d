# Combined control (thesis CB): cruise control and lane keeping at once; the target velocity
# changes at random.
name: CombinedControl-v0
network: highway_eight
controls: throttle_steer
observation: combined
reward: combined_control
spawn:
  mode: road
  lane: bridge_1
  count: 6
time_limit: 3000
max_offset: 1.62
target_speed:
  range: [30.0, 90.0]     # [km/h]
  interval: [100, 400]    # steps
