run:
  task: LaneKeeping-v0
  algo: sac
  seed: 2
  steps: 100000
  n_envs: 1
  eval_every: 10000
  eval_episodes: 5
  overrides: {}
  device: auto
  torch_threads: 1
  baseline: false
  keep_checkpoints: all
  hyperparameter_root: null
  sim_isolation: auto
  agents: null
hyperparameter_file: train/LaneKeeping-v0/sac.yaml
hyperparameters:
  action_type: continuous
  policy: MlpPolicy
  policy_kwargs:
    net_arch:
    - 64
    - 64
    features_extractor_class: null
    features_extractor_kwargs: null
  normalize_observations: true
  learning_rate: 0.001
  buffer_size: 1000000
  learning_starts: 100
  batch_size: 256
  tau: 0.005
  gamma: 0.98
  train_freq: 1
  gradient_steps: 1
  n_steps: 1
  ent_coef: auto
  target_update_interval: 1
  target_entropy: auto
eval_seeds:
- 1000
- 1001
- 1002
- 1003
- 1004
