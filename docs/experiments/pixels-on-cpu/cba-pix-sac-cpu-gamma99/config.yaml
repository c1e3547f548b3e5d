run:
  task: AdaptiveCombinedControlPixels-v0
  algo: sac
  seed: 0
  steps: 60000
  n_envs: 1
  eval_every: 10000
  eval_episodes: 5
  overrides:
    normalize_observations: true
    gamma: 0.99
    learning_rate: 0.001
  device: auto
  torch_threads: 1
  baseline: true
  keep_checkpoints: all
  hyperparameter_root: cpu
  sim_isolation: auto
  observation: default
  scenario: null
  agents: null
hyperparameter_file: /work/main/train/cpu/AdaptiveCombinedControlPixels-v0/sac.yaml
hyperparameters:
  action_type: continuous
  policy: MultiInputPolicy
  policy_kwargs:
    net_arch:
    - 256
    - 256
    features_extractor_class: null
    features_extractor_kwargs: null
  normalize_observations: true
  pretrained_encoder:
    target: privileged
    features_dim: 64
    frames: 20000
    epochs: 8
    batch_size: 128
    learning_rate: 0.001
    action_noise: 0.3
  augmentation: none
  learning_rate: 0.001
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
eval_seeds:
- 1000
- 1001
- 1002
- 1003
- 1004
