run:
  task: CruiseControl-v0
  algo: tqc
  seed: 0
  steps: 20000
  n_envs: 1
  eval_every: 5000
  eval_episodes: 5
  overrides: {}
  device: cpu
  torch_threads: 1
  baseline: true
  keep_checkpoints: last
  hyperparameter_root: cpu
  sim_isolation: auto
  observation: default
  scenario: null
  agents: null
hyperparameter_file: /work/main/train/cpu/CruiseControl-v0/tqc.yaml
hyperparameters:
  action_type: continuous
  policy: MlpPolicy
  policy_kwargs:
    net_arch:
    - 256
    - 256
    features_extractor_class: null
    features_extractor_kwargs: null
    n_quantiles: 25
    n_critics: 2
  normalize_observations: false
  pretrained_encoder: null
  augmentation: none
  learning_rate: 0.0003
  buffer_size: 1000000
  learning_starts: 100
  batch_size: 256
  tau: 0.005
  gamma: 0.99
  train_freq: 1
  gradient_steps: 1
  n_steps: 1
  ent_coef: auto
  target_update_interval: 1
  target_entropy: auto
  top_quantiles_to_drop_per_net: 2
eval_seeds:
- 1000
- 1001
- 1002
- 1003
- 1004
