# An overnight study for one CPU machine (a laptop): the two cheapest vector tasks x two
# continuous (sac, tqc) and two discrete (dqn, iqn) algorithms x 3 seeds = 24 runs, with the
# hyperparameter files of train/ as they are (no overrides).
#
#   sumo-rl-drive study train/studies/cpu.yaml --workers 2 --out runs
#
# Estimated duration (an estimate, not a measured run of this file): training steps per second
# of one run with one torch thread, measured on the project's 2-vCPU development machine
# (model.learn after the first updates, per CPU-second of the run's process, i.e. a run with a
# core to itself; docs/experiments/studies.md):
#
#                    sac   tqc   dqn   iqn    [steps/s]
#   CruiseControl-v0  43    23   690    89
#   LaneKeeping-v0    41    24   460   104
#
# One seed of the four algorithms costs 50,000 x (1/43 + 1/23 + 1/690 + 1/89) = 4,000 s on
# CruiseControl-v0 and 100,000 x (1/41 + 1/24 + 1/460 + 1/104) = 7,800 s on LaneKeeping-v0;
# three seeds: 35,300 s = 9.8 core-hours of training, plus evaluations (a few percent). With
# --workers 2 on two free cores: about 5-6 hours; --workers 4 on four: about 3 hours (the
# longest run, tqc on LaneKeeping-v0, takes about 70 minutes at these rates). A slower or busy
# machine takes proportionally longer: `sumo-rl-drive train` prints the steps/s of each run.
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
