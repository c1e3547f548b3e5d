# Smoke study: does the whole pipeline (study file -> one train process per run -> run folders)
# work on this machine? Two tasks (a vector and a pixel one) x two algorithm families x two
# seeds = 8 short runs with small networks and buffers. Nothing here is meant to learn.
#
#   sumo-rl-drive study train/studies/smoke.yaml --workers 2 --out runs/smoke
#
# Measured wall-clock time: see docs/experiments/studies.md.
name: smoke
tasks: [CruiseControl-v0, LaneKeepingPixels-v0]
algos: [sac, dqn]
seeds: [0, 1]
steps:                     # [environment steps] per run
  CruiseControl-v0: 2000
  LaneKeepingPixels-v0: 1000   # every update runs the CNN: the slow part of this study
eval_every: 1000           # [environment steps] between checkpoints
eval_episodes: 1           # fixed-seed evaluation episodes per checkpoint
resources:
  cpus: 1                  # one core (and one torch thread) per run
overrides:
  "*":                     # every run: small networks, a small buffer, early updates
    learning_starts: 200
    buffer_size: 5000
    batch_size: 32
    policy_kwargs:
      net_arch: [64]
  sac:                     # one update every 2 steps (SAC's default: every step)
    train_freq: 2
  LaneKeepingPixels-v0:    # the pixel task: fewer, smaller updates and a small CNN embedding
    batch_size: 16
    train_freq: 8          # one update every 8 steps (wins over sac's 2; DQN's default: 4)
    policy_kwargs:
      features_extractor_kwargs:
        cnn_output_dim: 32
