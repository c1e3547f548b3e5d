run:
  task: Navigation-v0
  algo: sac
  seed: 0
  steps: 60000
  n_envs: 1
  eval_every: 10000
  eval_episodes: 5
  overrides: {}
  device: auto
  torch_threads: 1
  baseline: true
  keep_checkpoints: all
  hyperparameter_root: null
  sim_isolation: auto
  observation: default
  scenario: null
  agents: null
hyperparameter_file: /work/main/train/Navigation-v0/sac.yaml
hyperparameters:
  action_type: continuous
  policy: SharedExtractorSACPolicy
  policy_kwargs:
    net_arch:
    - 512
    - 512
    features_extractor_class: ImageVectorExtractor
    features_extractor_kwargs: null
  normalize_observations: false
  pretrained_encoder: null
  augmentation: none
  learning_rate: 0.0003
  buffer_size: 100000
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
distill:
  teacher: baseline
  labels: 6000
  iterations: 10
  epochs: 4
  batch_size: 64
  learning_rate: 0.0003
  beta:
  - 1.0
  - 0.5
  - 0.25
  - 0.0
  balance: 1.0
  dataset_cap: 60000
  episode_steps: 1000
  finetune_steps: 0
teacher:
  kind: baseline
  task: Navigation-v0
labels: 60000
