# The thesis grid: all eleven tasks x the eight algorithms x 5 seeds = 440 runs, with the
# hyperparameter files of train/<task>/<algo>.yaml as they are (no overrides). Cluster-sized:
#
#   sumo-rl-drive study train/studies/thesis.yaml --ray auto --out /shared/runs
#
# (on a cluster --out must be a folder every node reaches under the same path; see
# docs/experiments/studies.md).
#
# Budgets (steps) are the project's reading, NOT numbers from the thesis. The only training
# lengths we take from the thesis text are two observations: TQC on ObstacleAvoidance-v0
# reached its minimal termination rate after about 1.3 million steps, and SAC on
# AdaptiveNavigation-v0 stayed flat for about 2.5 million steps. So ObstacleAvoidance-v0
# gets 2 million steps (room after 1.3 million to see the rate stay down) and
# AdaptiveNavigation-v0 4 million (past the 2.5-million-step plateau). The other budgets are
# scaled to the tasks' difficulty as we read it: one-channel control on vectors first, then
# pixels, combined control, adaptive (traffic) variants and navigation.
#
# Evaluation: 30 fixed-seed episodes per checkpoint for the two navigation tasks, as in the
# thesis; 10 for the others (the project's choice). About 50-100 checkpoints per run.
#
# Size: 17.5 million environment steps per (algo, seed) over the eleven tasks, 700 million in
# all. At 50-100 steps/s per run (the order of docs/algorithms/ and docs/experiments/studies.md
# for these networks on one CPU core) that is 80-160 days of runs back to back: a cluster job.
#
# Memory: the pixel tasks' replay buffers hold 100,000 transitions (1.3 GiB per run; 3.9 GiB
# for the three-frame tasks AdaptiveCombinedControlPixels-v0 and AdaptiveNavigation-v0).
name: thesis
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
algos: [dqn, double_dqn, qrdqn, iqn, ddpg, td3, sac, tqc]
seeds: [0, 1, 2, 3, 4]
steps:                                       # [environment steps] per run (project's reading)
  CruiseControl-v0: 250_000
  AdaptiveCruiseControl-v0: 500_000
  LaneKeeping-v0: 500_000
  LaneKeepingPixels-v0: 1_000_000
  CombinedControl-v0: 1_000_000
  CombinedControlPixels-v0: 1_500_000
  AdaptiveCombinedControl-v0: 1_500_000
  AdaptiveCombinedControlPixels-v0: 2_250_000
  ObstacleAvoidance-v0: 2_000_000            # thesis: TQC's minimal termination rate at ~1.3 M
  Navigation-v0: 3_000_000
  AdaptiveNavigation-v0: 4_000_000           # thesis: SAC flat for ~2.5 M
eval_every:                                  # [environment steps] between checkpoints
  CruiseControl-v0: 5_000
  AdaptiveCruiseControl-v0: 10_000
  LaneKeeping-v0: 10_000
  LaneKeepingPixels-v0: 20_000
  CombinedControl-v0: 20_000
  CombinedControlPixels-v0: 25_000
  AdaptiveCombinedControl-v0: 25_000
  AdaptiveCombinedControlPixels-v0: 25_000
  ObstacleAvoidance-v0: 25_000
  Navigation-v0: 40_000
  AdaptiveNavigation-v0: 50_000
eval_episodes:                               # fixed-seed episodes per checkpoint
  "*": 10
  Navigation-v0: 30                          # as in the thesis
  AdaptiveNavigation-v0: 30                  # as in the thesis
resources:
  cpus: 2                                    # per run: cores, and its torch threads
  gpus: 0                                    # Ray only; e.g. 0.25 to share a GPU by 4 runs
device: auto                                 # cuda where a run sees a GPU, else cpu
