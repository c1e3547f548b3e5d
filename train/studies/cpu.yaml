# An overnight study for one CPU machine (a laptop): the two cheapest vector tasks x two
# continuous (sac, tqc) and two discrete (dqn, iqn) algorithms x 3 seeds = 24 runs, with the
# hyperparameter files of train/ as they are (no overrides).
#
#   sumo-rl-drive study train/studies/cpu.yaml --workers 2 --out runs
#
# Estimated duration (an estimate, not a measured run of this file), from the training steps per
# second of one run with one torch thread and a core to itself, measured by the cpu-hour study
# (train/studies/cpu-hour.yaml, 2 workers on the project's 2-vCPU development machine;
# docs/experiments/cpu-hour/):
#
#                    sac   tqc   dqn   iqn    [steps/s]
#   CruiseControl-v0  54-61 27-30 ~1000 123-142
#   LaneKeeping-v0   153-159  *   406-679  **
#
#   * tqc on LaneKeeping-v0 here keeps the table's 2 x 256 networks (the cpu-hour study ran it
#     with 2 x 64, 38-48 steps/s): taken as CruiseControl-v0's 27-30.
#   ** not measured on an idle machine: taken as CruiseControl-v0's 123-142.
#   sac on LaneKeeping-v0 trains the main job's file (2 x 64 networks, hence the higher rate).
#
# One seed of the four algorithms costs 50,000 x (1/57 + 1/29 + 1/1000 + 1/135) = 3,000 s on
# CruiseControl-v0 and 100,000 x (1/156 + 1/28 + 1/550 + 1/135) = 5,100 s on LaneKeeping-v0;
# three seeds: about 24,500 s = 6.8 core-hours of training, plus evaluations (a few percent;
# more on LaneKeeping-v0, whose good policies drive full 3,000-step evaluation episodes). With
# --workers 2 on two free cores: about 3.5-4 hours; --workers 4 on four: about 2 hours (the
# longest run, tqc on LaneKeeping-v0, takes about an hour). A slower or busy machine takes
# proportionally longer: `sumo-rl-drive train` prints the steps/s of each run.
name: cpu
tasks: [CruiseControl-v0, LaneKeeping-v0]
algos: [sac, tqc, dqn, iqn]
seeds: [0, 1, 2]
steps:                          # [environment steps] per run
  CruiseControl-v0: 50_000      # 280-step episodes: about 180 of them
  LaneKeeping-v0: 100_000       # episodes of up to 3,000 steps
eval_every:                     # [environment steps] between checkpoints
  CruiseControl-v0: 5_000
  LaneKeeping-v0: 10_000
eval_episodes: 5                # fixed-seed evaluation episodes per checkpoint
resources:
  cpus: 1                       # per run: one core, one torch thread
device: cpu
