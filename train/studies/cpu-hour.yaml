# A CPU study of about an hour on two cores: the two cheapest vector tasks x two continuous
# (sac, tqc) and two discrete (dqn, iqn) algorithms x 3 seeds = 24 runs of 20,000 steps.
# Its report is in docs/experiments/cpu-hour/ (duration measured there).
#
#   sumo-rl-drive study train/studies/cpu-hour.yaml --workers 2 --out runs/cpu-hour
#   sumo-rl-drive report runs/cpu-hour --out docs/experiments/cpu-hour
#
# 20,000 steps is a short budget for the files' schedules, so the study shortens them the same
# way for every algorithm of a family (overrides below, with the reason of each).
name: cpu-hour
tasks: [CruiseControl-v0, LaneKeeping-v0]
algos: [sac, tqc, dqn, iqn]
seeds: [0, 1, 2]
steps: 20_000                   # [environment steps] per run
eval_every: 2_000               # [environment steps] between checkpoints
eval_episodes: 5                # fixed-seed evaluation episodes per checkpoint (seeds 1000-1004)
resources:
  cpus: 1                       # per run: one core, one torch thread
device: cpu
overrides:
  # the DQN family: the files' schedules are for 10^6 steps (learning rate 5e-5 or 1e-4, target
  # copied every 10,000 steps); these four are the short-budget settings of the slow IQN vs
  # QR-DQN learning check (tests/algos/test_learning_cruise.py)
  dqn: &short_budget
    learning_rate: 0.001
    learning_starts: 1_000
    target_update_interval: 1_000
    exploration_fraction: 0.2
  iqn: *short_budget
  # LaneKeeping-v0: every algorithm gets what the main job's file (train/LaneKeeping-v0/sac.yaml)
  # found for the task: observations scaled by running statistics, discount 0.98
  LaneKeeping-v0:
    normalize_observations: true
    gamma: 0.98
  # TQC on LaneKeeping-v0: SAC's learning rate and network of that file, so the two differ only
  # in the critic (the table's 2 x 256 would also triple its time)
  LaneKeeping-v0/tqc:
    learning_rate: 0.001
    policy_kwargs:
      net_arch: [64, 64]
