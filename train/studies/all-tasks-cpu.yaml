# The thesis's chapter 4 on all eleven tasks, sized for the 2-core CPU machine (issue 22): every
# task with the best and worst algorithms of the thesis's families, SAC and TQC (continuous)
# and IQN and DQN (the discrete, relative-control variant), 3 seeds, on the CPU profile
# (train/cpu/: for the five vector tasks those are the thesis files; for the six pixel tasks a
# frozen encoder pretrained on the privileged vector, docs/algorithms/pixels-on-cpu.md).
# Arms add the algorithms the thesis's claims name (DDPG and TD3 on CruiseControl-v0, QR-DQN on
# LaneKeeping-v0, Double DQN on AdaptiveCombinedControl-v0) and the pixel students (DAgger from
# the baseline controller), labelled as such (runs in <out>/arms/<name>/).
#
#   sumo-rl-drive study train/studies/all-tasks-cpu.yaml --workers 2 --out runs/all-tasks
#   sumo-rl-drive report runs/all-tasks --out docs/experiments/all-tasks
#
# It resumes where it stopped (run it again with the same --out). Not run yet: its results, when
# made, go to docs/experiments/all-tasks/.
#
# Estimated duration (an estimate, not a measured run of this file). Training steps/s of one run
# with one torch thread: the vector tasks from the cpu-hour study (idle cores; CruiseControl-v0
# sac 57, tqc 29, dqn ~1,000, iqn 135; LaneKeeping-v0 sac 156 with its 2 x 64 file, tqc 28), the
# other vector tasks taken as CruiseControl-v0's; the pixel tasks from `sumo-rl-drive bench
# profiles` on the CPU profile (docs/bench/profiles.json, measured on a loaded machine: sac
# 16-45, tqc 13-30, dqn 140-304, iqn 29-81). One seed of the main grid then trains about
# 16,300 s (the navigation tasks at 10,000 steps, 1,800 s each; the other pixel tasks 1,500-
# 2,000 s; the vector tasks 1,000-1,300 s); three seeds 49,000 s. The arms: DDPG and TD3 on
# CruiseControl-v0 ~1,300 s, QR-DQN and Double DQN ~300 s, the students ~12,000 s (their labels
# at the rates of docs/experiments/distillation.md). With evaluations (about 15 %): about
# 72,000 s of runs, 8-10 h with --workers 2 on the two cores (the lower end where the pixel
# rates, taken from a loaded machine, are an idle core's). 162 runs.
name: all-tasks-cpu
tasks:
  - CruiseControl-v0
  - AdaptiveCruiseControl-v0
  - LaneKeeping-v0
  - LaneKeepingPixels-v0
  - CombinedControl-v0
  - CombinedControlPixels-v0
  - AdaptiveCombinedControl-v0
  - AdaptiveCombinedControlPixels-v0
  - ObstacleAvoidance-v0
  - Navigation-v0
  - AdaptiveNavigation-v0
algos: [sac, tqc, iqn, dqn]
seeds: [0, 1, 2]
hyperparameters: cpu
steps:                          # [environment steps] per run
  "*": 20_000
  Navigation-v0: 10_000         # 2 h of SAC reached no target (docs/algorithms/pixels-on-cpu.md):
  AdaptiveNavigation-v0: 10_000 # these runs show the failure modes, not a learned route
eval_every:                     # [environment steps] between checkpoints
  "*": 5_000
  Navigation-v0: 5_000
  AdaptiveNavigation-v0: 5_000
eval_episodes:                  # fixed-seed evaluation episodes per checkpoint
  "*": 5
  Navigation-v0: 30             # success over 30 targets, as thesis 4.2.10
  AdaptiveNavigation-v0: 30
resources:
  cpus: 1                       # per run: one core, one torch thread
device: cpu
keep_checkpoints: last          # the replay buffers of 150 runs would not fit the disk
overrides:
  # the DQN family: the files' schedules are for 10^6 steps; the short-budget settings of the
  # cpu-hour study (train/studies/cpu-hour.yaml)
  dqn: &short_budget
    learning_rate: 0.001
    learning_starts: 1_000
    target_update_interval: 1_000
    exploration_fraction: 0.2
  iqn: *short_budget
  # the lane-keeping family: what the main job's file found for the task (scaled observations,
  # discount 0.98), as in the cpu-hour study
  LaneKeeping-v0: &lane
    normalize_observations: true
    gamma: 0.98
  LaneKeepingPixels-v0: *lane
  CombinedControlPixels-v0:     # the settings that reached the target on this task
    normalize_observations: true
    gamma: 0.98
    learning_rate: 0.001
arms:
  - name: claims-ddpg-td3       # DDPG and TD3 struggle to pick up speed on CC (thesis 4.2.1)
    tasks: [CruiseControl-v0]
    algos: [ddpg, td3]
    seeds: [0, 1, 2]
    hyperparameters: cpu
    steps: 20_000
    eval_every: 5_000
    eval_episodes: 5
  - name: claims-qrdqn           # IQN beats QR-DQN on LK (4.2.3): QR-DQN with the grid's IQN settings
    tasks: [LaneKeeping-v0]
    algos: [qrdqn]
    seeds: [0, 1, 2]
    hyperparameters: cpu
    steps: 20_000
    eval_every: 5_000
    eval_episodes: 5
    overrides:
      "*": {learning_rate: 0.001, learning_starts: 1_000, target_update_interval: 1_000,
            exploration_fraction: 0.2, normalize_observations: true, gamma: 0.98}
  - name: claims-double-dqn     # DQN diverges on CBA where Double DQN learns (4.2.7): Double DQN
    tasks: [AdaptiveCombinedControl-v0]   # with the grid's DQN settings
    algos: [double_dqn]
    seeds: [0, 1, 2]
    hyperparameters: cpu
    steps: 20_000
    eval_every: 5_000
    eval_episodes: 5
    overrides:
      "*": {learning_rate: 0.001, learning_starts: 1_000, target_update_interval: 1_000,
            exploration_fraction: 0.2}
  - name: students              # pixel students of the baseline controller (DAgger): a separate arm
    tasks:
      - LaneKeepingPixels-v0
      - CombinedControlPixels-v0
      - AdaptiveCombinedControlPixels-v0
      - ObstacleAvoidance-v0
    algos: [sac]
    seeds: [0, 1, 2]
    eval_episodes: 5
    teacher: {teacher: baseline, labels: 4_000, iterations: 4}
    overrides:
      "*":
        buffer_size: 1_000      # not filled (no fine-tuning)
  - name: students-navigation   # the navigation students need more labels (distillation.md)
    tasks: [Navigation-v0, AdaptiveNavigation-v0]
    algos: [sac]
    seeds: [0, 1, 2]
    eval_episodes: 30
    teacher: {teacher: baseline, labels: 6_000, iterations: 6}
    overrides:
      "*":
        buffer_size: 1_000
