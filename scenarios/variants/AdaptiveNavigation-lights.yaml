# Adaptive navigation (thesis NAVA) with traffic lights: rural_junctions with lights at its four X junctions
# (SUMO runs them; SUMO traffic obeys them). Running a red light ends the episode as a failure.
name: AdaptiveNavigation-v0
network: rural_junctions_lights
controls: throttle_steer
observation: navigation_pixels
pixels: true
reward: adaptive_combined_control
frame_stack: 3
traffic:
  density: 5.0             # SUMO traffic over the whole map [veh/km/lane]
spawn:
  mode: anywhere          # the start of any lane, drawn uniformly
  offset: 5.0
  min_length: 40.0
time_limit: 3000
max_offset: 1.62
terminate_on_red_light: true  # entering a junction on red ends the episode (false: only info["red_light"])
navigation:
  min_route_length: 300.0   # [m]
  max_route_length: 1200.0  # [m]
  approach_distance: 50.0   # instructions within this distance of a junction [m]
  cruise_speed: 50.0        # [km/h]
  stop_distance: 25.0       # target velocity 0 this close to the target [m]
  target_radius: 5.0        # [m]
view:                       # wider, further ahead: the junction ahead is visible
  ahead: 50.0
  behind: 10.0
  side: 30.0
