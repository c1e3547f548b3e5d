"""DoubleDQN: double-Q targets vs DQN targets, training, logging, save/load."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import torch as th
from stable_baselines3 import DQN
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.logger import configure
from stable_baselines3.common.type_aliases import ReplayBufferSamples

from sumo_rl_drive.algos import DoubleDQN

SMALL = dict(
    learning_starts=10_000,  # collect only, no update, until told otherwise
    buffer_size=2_000,
    batch_size=64,
    policy_kwargs=dict(net_arch=[32, 32]),
    seed=0,
    device="cpu",
)


def dqn_targets(model: DQN, replay_data: ReplayBufferSamples) -> th.Tensor:
    """SB3 DQN's target (as in ``DQN.train``): r + (1 - d) * gamma * max_a Q_target(s', a)."""
    with th.no_grad():
        next_q = model.q_net_target(replay_data.next_observations).max(dim=1).values.reshape(-1, 1)
        return replay_data.rewards + (1 - replay_data.dones) * model.gamma * next_q


def test_targets_differ_from_dqn_exactly_where_argmaxes_differ() -> None:
    dqn = DQN("MlpPolicy", "CartPole-v1", **SMALL)  # type: ignore[arg-type]
    ddqn = DoubleDQN("MlpPolicy", "CartPole-v1", **SMALL)  # type: ignore[arg-type]
    ddqn.policy.load_state_dict(dqn.policy.state_dict())
    # Make the online network differ from the target network, identically in both models.
    with th.no_grad():
        generator = th.Generator().manual_seed(1)
        for param in dqn.q_net.parameters():
            param.add_(0.5 * th.randn(param.shape, generator=generator))
    ddqn.q_net.load_state_dict(dqn.q_net.state_dict())

    dqn.learn(600)  # fills the replay buffer (learning_starts not reached)
    replay_data = dqn.replay_buffer.sample(512)  # type: ignore[union-attr]

    with th.no_grad():
        online_argmax = ddqn.q_net(replay_data.next_observations).argmax(dim=1)
        target_argmax = ddqn.q_net_target(replay_data.next_observations).argmax(dim=1)
    not_done = replay_data.dones.flatten() == 0
    differ = (online_argmax != target_argmax) & not_done
    assert differ.any() and (~differ).any(), "the batch must contain both cases"

    double_targets = ddqn.compute_target_q_values(replay_data).flatten()
    plain_targets = dqn_targets(dqn, replay_data).flatten()
    assert th.allclose(double_targets[~differ], plain_targets[~differ])
    # Where the argmaxes differ Q_target(s', a_online) < max_a Q_target(s', a): strictly smaller.
    assert (double_targets[differ] < plain_targets[differ]).all()

    # And the double target is exactly Q_target(s', argmax Q_online(s', .)).
    with th.no_grad():
        next_target_q = ddqn.q_net_target(replay_data.next_observations)
    chosen = next_target_q.gather(1, online_argmax.view(-1, 1)).flatten()
    expected = (
        replay_data.rewards.flatten() + (1 - replay_data.dones.flatten()) * ddqn.gamma * chosen
    )
    assert th.allclose(double_targets, expected)


def test_train_updates_and_logs(tmp_path: Path) -> None:
    model = DoubleDQN(
        "MlpPolicy",
        "CartPole-v1",
        learning_starts=100,
        buffer_size=1_000,
        batch_size=16,
        target_update_interval=50,
        policy_kwargs=dict(net_arch=[16]),
        seed=0,
        device="cpu",
    )
    model.set_logger(configure(str(tmp_path), ["csv"]))
    before = [p.detach().clone() for p in model.q_net.parameters()]
    model.learn(400, log_interval=1)
    assert model._n_updates > 0
    assert any(not th.equal(b, p) for b, p in zip(before, model.q_net.parameters(), strict=True))
    header = (tmp_path / "progress.csv").read_text().splitlines()[0].split(",")
    assert "train/loss" in header


def test_save_load_identical_predictions(tmp_path: Path) -> None:
    model = DoubleDQN(
        "MlpPolicy",
        "CartPole-v1",
        learning_starts=50,
        buffer_size=500,
        batch_size=16,
        policy_kwargs=dict(net_arch=[16]),
        seed=0,
        device="cpu",
    )
    model.learn(200)
    model.save(tmp_path / "ddqn")
    loaded = DoubleDQN.load(tmp_path / "ddqn", device="cpu")
    assert type(loaded) is DoubleDQN
    observations = np.random.default_rng(0).normal(size=(64, 4)).astype(np.float32)
    actions, _ = model.predict(observations, deterministic=True)
    loaded_actions, _ = loaded.predict(observations, deterministic=True)
    np.testing.assert_array_equal(actions, loaded_actions)
    with th.no_grad():
        obs_t = th.as_tensor(observations)
        assert th.equal(model.q_net(obs_t), loaded.q_net(obs_t))


def test_policy_aliases_are_sb3_dqn_policies() -> None:
    from stable_baselines3.dqn import policies as sb3_policies

    from sumo_rl_drive.algos.double_dqn import CnnPolicy, MlpPolicy, MultiInputPolicy

    assert MlpPolicy is sb3_policies.MlpPolicy
    assert CnnPolicy is sb3_policies.CnnPolicy
    assert MultiInputPolicy is sb3_policies.MultiInputPolicy
    assert DoubleDQN.policy_aliases["MlpPolicy"] is MlpPolicy


def test_vec_env_training() -> None:
    env = make_vec_env(lambda: gym.make("CartPole-v1"), n_envs=2, seed=0)
    model = DoubleDQN(
        "MlpPolicy", env, learning_starts=50, buffer_size=500, batch_size=16, seed=0, device="cpu"
    )
    model.learn(300)
    assert model.num_timesteps >= 300
    assert model._n_updates > 0
