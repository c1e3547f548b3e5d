"""The eight algorithms of the thesis on the tiny Dict env and on vector envs: learn, save, load.

Each run is a few hundred steps with a tiny buffer and early ``learning_starts`` so that every
algorithm performs real updates (through SB3's ``learn``, a VecEnv and a callback); after saving
and loading, deterministic predictions must be identical.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.vec_env import DummyVecEnv

from sumo_rl_drive.algos import (
    ALGORITHMS,
    CONTINUOUS_ALGORITHMS,
    DISCRETE_ALGORITHMS,
    SHARED_EXTRACTOR_POLICIES,
    ImageVectorExtractor,
)


class StepCounter(BaseCallback):
    """Counts ``_on_step`` calls (one per VecEnv step)."""

    def __init__(self) -> None:
        super().__init__()
        self.calls = 0

    def _on_step(self) -> bool:
        self.calls += 1
        return True


def algo_kwargs(name: str, policy_kwargs: dict[str, Any]) -> dict[str, Any]:
    """Tiny, fast settings; algorithm-specific sizes kept small."""
    policy_kwargs = dict(policy_kwargs)
    kwargs: dict[str, Any] = dict(
        learning_starts=60, buffer_size=300, batch_size=8, seed=0, device="cpu"
    )
    if name == "qrdqn":
        policy_kwargs["n_quantiles"] = 8
    if name == "iqn":
        kwargs.update(n_quantiles=8, n_target_quantiles=8, n_action_quantiles=8)
    if name == "tqc":
        policy_kwargs["n_quantiles"] = 5
    if name in DISCRETE_ALGORITHMS:
        kwargs.update(target_update_interval=50)
    else:
        kwargs.update(train_freq=2)
    kwargs["policy_kwargs"] = policy_kwargs
    return kwargs


def sample_observations(env: Any, n: int) -> Any:
    space = env.observation_space
    space.seed(123)
    samples = [space.sample() for _ in range(n)]
    if isinstance(space, gym.spaces.Dict):
        return {key: np.stack([s[key] for s in samples]) for key in space.spaces}
    return np.stack(samples)


def learn_save_load(
    name: str, policy: Any, env: Any, policy_kwargs: dict[str, Any], steps: int, tmp_path: Path
) -> OffPolicyAlgorithm:
    algo = ALGORITHMS[name]
    model = algo(policy, env, **algo_kwargs(name, policy_kwargs))
    counter = StepCounter()
    model.learn(steps, callback=counter)
    assert model.num_timesteps >= steps
    assert counter.calls == model.num_timesteps // model.n_envs
    assert model._n_updates > 0, f"{name} did no update"

    model.save(tmp_path / name)
    loaded = algo.load(tmp_path / name, device="cpu")
    assert type(loaded) is algo
    assert type(loaded.policy) is type(model.policy)
    observations = sample_observations(env, 16)
    actions, _ = model.predict(observations, deterministic=True)
    loaded_actions, _ = loaded.predict(observations, deterministic=True)
    np.testing.assert_array_equal(actions, loaded_actions)
    return model


DICT_NETS: dict[str, Any] = dict(
    features_extractor_class=ImageVectorExtractor,
    features_extractor_kwargs=dict(cnn_output_dim=32),
    net_arch=[32],
)


@pytest.mark.parametrize("name", DISCRETE_ALGORITHMS)
def test_discrete_dict_env(name: str, make_dict_env: Callable[..., Any], tmp_path: Path) -> None:
    model = learn_save_load(
        name, "MultiInputPolicy", make_dict_env(continuous=False), DICT_NETS, 200, tmp_path
    )
    assert any(isinstance(m, ImageVectorExtractor) for m in model.policy.modules())


@pytest.mark.parametrize("name", CONTINUOUS_ALGORITHMS)
@pytest.mark.parametrize("variant", ["separate", "sb3-shared", "critic-shared"])
def test_continuous_dict_env(
    name: str, variant: str, make_dict_env: Callable[..., Any], tmp_path: Path
) -> None:
    policy: Any = (
        SHARED_EXTRACTOR_POLICIES[name] if variant == "critic-shared" else "MultiInputPolicy"
    )
    policy_kwargs = dict(DICT_NETS, share_features_extractor=variant != "separate")
    model = learn_save_load(
        name, policy, make_dict_env(continuous=True, n_channels=3), policy_kwargs, 150, tmp_path
    )
    actor: Any = model.policy.actor  # type: ignore[union-attr]
    critic: Any = model.policy.critic  # type: ignore[union-attr]
    assert isinstance(actor.features_extractor, ImageVectorExtractor)
    assert (critic.features_extractor is actor.features_extractor) == (variant != "separate")


@pytest.mark.parametrize("name", list(ALGORITHMS))
def test_vector_env(name: str, tmp_path: Path) -> None:
    env_id = "CartPole-v1" if name in DISCRETE_ALGORITHMS else "Pendulum-v1"
    env = make_vec_env(env_id, n_envs=2, seed=0, vec_env_cls=DummyVecEnv)
    learn_save_load(name, "MlpPolicy", env, dict(net_arch=[32]), 300, tmp_path)
