# Scenario of AdaptiveNavigation-v0,
# written by `sumo-rl-drive scenario new`: every key, with its meaning, unit, range and
# default. Check it with `sumo-rl-drive scenario check FILE`;
# use it with gym.make('sumo_rl_drive/AdaptiveNavigation-v0', scenario=FILE).
# task id, e.g. LaneKeeping-v0; required
name: AdaptiveNavigation-v0
# bundled map name or SUMO network path; required
network: networks/town/town.net.xml
# SUMO vehicle class the ego (and every other car of ours) drives as: only lanes it may use are road
# (e.g. vip on a race track, bus, truck); default passenger
vehicle_class: passenger
# channels the agent controls; one of steer, throttle, throttle_steer; required
controls: throttle_steer
# observation vector name (observations.VECTORS); required
observation: navigation_pixels
# add the top-down image; default false
pixels: true
# reward name (envs.rewards.REWARDS); required
reward: adaptive_combined_control
# Where episodes start; required
spawn:
  # one of road, road_start, anywhere; default road
  mode: anywhere
  # lane id where the road starts; default null
  lane: null
  # number of spawn points; >= 1, <= 100; default 6
  count: 6
  # distance from the lane start [m]; >= 0; default 5.0
  offset: 5.0
  # the road from a spawn point must be this long [m]; >= 0; default 0.0
  min_length: 40.0
  # initial speed [km/h]; >= 0, <= 200; default 0.0
  speed: 0.0
  # road mode: every point on `lane` (one) or point i on lane i mod n of the n lanes of its road
  # (all); one of one, all; default one
  lanes: one
# steps before truncation; >= 1; default 3000
time_limit: 3000
# lane offset ending the episode, inf for none [m]; > 0; default 1.62
max_offset: 1.62
# entering a junction while the ego's traffic light shows red ends the episode as a failure (false:
# only info['red_light'] says so); default true
terminate_on_red_light: true
# uncontrolled throttle (None: the agent's or fixed 0); default null
throttle: null
# to set it, replace the line above with (defaults shown):
# throttle:
#   # throttle values [-]; default [0.1, 0.5]
#   range: [0.1, 0.5]
#   # steps between changes; default [30, 120]
#   interval: [30, 120]
#   # throttle cut above [km/h]; > 0; default 90.0
#   speed_limit: 90.0
# random target velocity (cruise and combined tasks); default null
target_speed: null
# to set it, replace the line above with (defaults shown):
# target_speed:
#   # targets [km/h]; default [30.0, 110.0]
#   range: [30.0, 110.0]
#   # steps between changes; default [100, 300]
#   interval: [100, 300]
#   # target 0 within this distance of the end of the spawn road [m] (None: never); > 0; default
#   # null
#   stop_before_road_end: null
# navigation tasks; default null
navigation:
  # shortest route [m]; > 0; default 300.0
  min_route_length: 300.0
  # longest route [m]; > 0; default 1500.0
  max_route_length: 1200.0
  # instructions within this distance of a junction [m]; > 0; default 50.0
  approach_distance: 50.0
  # target [km/h]; > 0, <= 130; default 50.0
  cruise_speed: 50.0
  # target velocity 0 within this distance of the end [m]; >= 0; default 25.0
  stop_distance: 25.0
  # success: stopped within this distance of the target [m]; > 0; default 5.0
  target_radius: 5.0
  # 'stopped' below [km/h]; > 0; default 0.5
  stopped_speed: 0.5
# observations stacked; >= 1, <= 16; default 1
frame_stack: 3
# Background traffic driven by SUMO's models: vehicles kept at a density on random routes; default
# 'the settings below'
traffic:
  # vehicles per km of lane [veh/km/lane]; >= 0, <= 100; default 2.0
  density: 5.0
  # exact number of vehicles (overrides density); >= 0, <= 2000; default null
  count: null
  # no vehicle spawns closer than this to an ego [m]; >= 0; default 60.0
  min_spawn_distance: 60.0
  # replacements inserted per step at most; >= 1; default 4
  max_spawns_per_step: 4
  # driver imperfection of SUMO's Krauss model [-]; >= 0, <= 1; default 0.5
  sigma: 0.5
  # spread of desired speed / speed limit [-]; >= 0, <= 0.5; default 0.1
  speed_factor_std: 0.1
  # car length [m]; > 0.5, <= 20; default 4.6
  length: 4.6
  # car width [m]; > 0.5, <= 3; default 1.8
  width: 1.8
  # shares of the vehicle kinds (car, truck, bus, motorcycle) [-]; default {car: 1.0}
  mix: {car: 1.0}
  # vehicles entering at rates, on top of the density; default []
  flows: []
  # each item: {edges: EDGES, rate: RATE, kind: null, begin: 0.0, end: null}
  # SUMO route files (.rou.xml) loaded as they are (their vehicles, flows and vTypes; a path
  # relative to the scenario file's folder); default []
  route_files: []
# A vehicle that appears in the ego's lane ahead, changes speed at random times, leaves; default
# 'the settings below'
front_vehicle:
  # present at reset [-]; >= 0, <= 1; default 0.0
  start_probability: 0.0
  # appearances per second while absent [1/s]; >= 0; default 0.0
  appear_rate: 0.0
  # distance ahead of the ego at appearance [m]; default [20.0, 80.0]
  distance_range: [20.0, 80.0]
  # range of the front vehicle's target speeds [km/h]; default [0.0, 90.0]
  speed_range: [0.0, 90.0]
  # time between target-speed changes [s]; default [3.0, 12.0]
  speed_change_interval: [3.0, 12.0]
  # time present before it leaves [s]; default [1000000000.0, 1000000000.0]
  lifetime_range: [1000000000.0, 1000000000.0]
  # leaves when farther than this from the ego [m]; > 0; default 150.0
  max_distance: 150.0
  # vehicle length [m]; > 0.5, <= 20; default 4.6
  length: 4.6
  # vehicle width [m]; > 0.5, <= 3; default 1.8
  width: 1.8
# Static obstacles placed in the ego's lane ahead and removed once the ego has passed; default 'the
# settings below'
obstacles:
  # new obstacles per second [1/s]; >= 0; default 0.0
  rate: 0.0
  # distance ahead of the ego when placed [m]; default [60.0, 120.0]
  distance_range: [60.0, 120.0]
  # obstacles on the road at once at most; >= 1; default 2
  max_active: 2
  # distance between obstacles [m]; >= 0; default 40.0
  min_gap: 40.0
  # removed once this far behind the ego [m]; >= 0; default 10.0
  remove_behind: 10.0
  # obstacle length [m]; > 0.1, <= 20; default 4.6
  length: 4.6
  # obstacle width [m]; > 0.1, <= 4; default 1.8
  width: 1.8
# neighbours within [m]; > 0; default 60.0
neighbour_radius: 60.0
# top-down observation view; default 'the settings below'
view:
  # visible distance ahead of the ego centre [m]; > 0; default 30.0
  ahead: 50.0
  # visible distance behind the ego centre [m]; >= 0; default 10.0
  behind: 10.0
  # visible distance to each side of the ego [m]; > 0; default 20.0
  side: 30.0
  # image width [px]; >= 8, <= 4096; default 84
  width: 84
  # image height [px]; >= 8, <= 4096; default 84
  height: 84
  # resolution of the cached static map layer as a multiple of this view's pixels per metre [-]; the
  # crop down-samples it by this factor; >= 1, <= 8; default 2
  oversample: 2
# multi-agent settings (None: a single-agent task); default null
agents: null
# to set it, replace the line above with (defaults shown):
# agents:
#   # most cars the task takes; >= 1, <= 64; default 16
#   max_agents: 16
#   # least distance between two cars' centres at spawn [m]; > 0; default 10.0
#   min_gap: 10.0
