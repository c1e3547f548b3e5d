# Smoke study: does the whole pipeline (study file -> one train process per run -> run folders)
# work on this machine? The main grid: two tasks (a vector and a pixel one) x two algorithm
# families x two seeds = 8 short runs with small networks and buffers. Two arms add one
# LaneKeepingPixels-v0 sac run each (into runs/smoke/arms/<arm>/): one on the CPU profile (a
# tiny frozen encoder pretrained first, cached in $SUMO_RL_DRIVE_CACHE or
# ~/.cache/sumo-rl-drive) and one pixel student distilled from the baseline controller by
# DAgger. Nothing here is meant to learn.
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
arms:                      # extra runs, each arm its own budget and files (not the overrides above)
  - name: cpu-profile      # train/cpu/LaneKeepingPixels-v0/sac.yaml: MLPs on a frozen encoder
    tasks: [LaneKeepingPixels-v0]
    algos: [sac]
    seeds: [0]
    hyperparameters: cpu
    steps: 600
    eval_every: 300
    eval_episodes: 1
    overrides:
      "*":
        pretrained_encoder: {frames: 300, epochs: 1}   # a tiny encoder (the file's: 20,000 x 8)
        learning_starts: 200
        buffer_size: 2000
        batch_size: 32
        train_freq: 8
        policy_kwargs:
          net_arch: [64]
  - name: student          # DAgger: one iteration of 300 labels from the baseline controller
    tasks: [LaneKeepingPixels-v0]
    algos: [sac]
    seeds: [0]
    eval_episodes: 1
    teacher: {teacher: baseline, labels: 300, iterations: 1}
    overrides:
      "*":
        buffer_size: 1000  # not filled (no fine-tuning); the file's 100,000 pixel transitions
