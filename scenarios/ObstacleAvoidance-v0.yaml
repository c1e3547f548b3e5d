# Obstacle avoidance (thesis OA): steer at velocities the agent does not control; static
# obstacles appear ahead in the ego's lane and are removed once passed; change lane to avoid.
name: ObstacleAvoidance-v0
network: highway_eight
controls: steer
observation: lane_keeping_pixels
pixels: true
reward: obstacle_avoidance
spawn:
  mode: road
  lane: bridge_1
  count: 6
time_limit: 3000
max_offset: 2.0           # half the 4 m lane: a lane change does not terminate [m]
throttle:
  range: [0.1, 0.4]
  interval: [30, 120]
  speed_limit: 70.0
obstacles:
  rate: 0.08              # new obstacles per second [1/s]
  distance_range: [60.0, 100.0]   # ahead of the ego when placed [m]
  max_active: 1
  remove_behind: 10.0
view:                       # further ahead than lane keeping's 30 m, so that an obstacle is seen
  ahead: 50.0               # in time: the baseline, changing lanes once one is within 28 m, hit
  behind: 10.0              # it or left the lane in 10 of 10 episodes; within 35, 40 or 42 m,
  side: 30.0                # in none of 10-20 (the thesis's front camera saw further still)
