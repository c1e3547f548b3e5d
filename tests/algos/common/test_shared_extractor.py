"""Shared features extractor of the actor-critic algorithms: which loss trains it.

Thesis 2.12.2 / SPEC 3: with a shared extractor, the actor loss must give no gradient into it.
``SharedExtractor*Policy`` implement that; stock SB3 does the opposite (pinned here so that a change
of SB3's behaviour is noticed).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import pytest
import torch as th
from sb3_contrib import TQC
from stable_baselines3 import DDPG, SAC, TD3
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from sumo_rl_drive.algos import (
    SHARED_EXTRACTOR_POLICIES,
    ImageVectorExtractor,
    SharedExtractorSACPolicy,
    SharedExtractorTD3Policy,
    SharedExtractorTQCPolicy,
)

ALGOS: dict[str, type[OffPolicyAlgorithm]] = {"ddpg": DDPG, "td3": TD3, "sac": SAC, "tqc": TQC}
SMALL_NETS: dict[str, Any] = dict(
    features_extractor_class=ImageVectorExtractor,
    features_extractor_kwargs=dict(cnn_output_dim=16),
    net_arch=[16],
)


def build(name: str, env: Any, thesis_routing: bool) -> OffPolicyAlgorithm:
    policy_kwargs = dict(SMALL_NETS, share_features_extractor=True)
    if name == "tqc":
        policy_kwargs.update(n_quantiles=5)
    policy: Any = SHARED_EXTRACTOR_POLICIES[name] if thesis_routing else "MultiInputPolicy"
    model = ALGOS[name](
        policy,
        env,
        learning_starts=10_000,
        buffer_size=200,
        batch_size=8,
        policy_kwargs=policy_kwargs,
        seed=0,
        device="cpu",
    )
    model.learn(40)  # fill the buffer, no update
    return model


def record_phases(model: OffPolicyAlgorithm, gradient_steps: int) -> dict[str, list[bool]]:
    """Run ``model.train`` and report, per optimizer step, whether extractor gradients preceded it.

    :return: ``{"actor": [...], "critic": [...]}``, one bool per optimizer step: True if some
        gradient reached the shared extractor since the previous optimizer step.
    """
    policy: Any = model.policy
    extractor = policy.actor.features_extractor
    assert policy.critic.features_extractor is extractor, "the extractor must be shared"
    touched = [False]
    phases: dict[str, list[bool]] = {"actor": [], "critic": []}

    def on_grad(grad: th.Tensor) -> None:
        touched[0] = True

    def recorder(name: str) -> Callable[..., None]:
        def hook(*_args: Any) -> None:
            phases[name].append(touched[0])
            touched[0] = False

        return hook

    handles = [p.register_hook(on_grad) for p in extractor.parameters()]
    handles.append(policy.actor.optimizer.register_step_pre_hook(recorder("actor")))
    handles.append(policy.critic.optimizer.register_step_pre_hook(recorder("critic")))
    model.train(gradient_steps=gradient_steps, batch_size=8)
    for handle in handles:
        handle.remove()
    return phases


@pytest.mark.parametrize("name", list(ALGOS))
def test_actor_loss_gives_no_gradient_into_shared_extractor(
    name: str, make_dict_env: Callable[..., Any]
) -> None:
    model = build(name, make_dict_env(continuous=True), thesis_routing=True)
    policy: Any = model.policy
    extractor = policy.actor.features_extractor
    extractor_params = {id(p) for p in extractor.parameters()}
    actor_opt_params = {id(p) for g in policy.actor.optimizer.param_groups for p in g["params"]}
    critic_opt_params = {id(p) for g in policy.critic.optimizer.param_groups for p in g["params"]}
    assert not extractor_params & actor_opt_params
    assert extractor_params <= critic_opt_params
    assert actor_opt_params, "the actor still optimises its own layers"

    before = [p.detach().clone() for p in extractor.parameters()]
    phases = record_phases(model, gradient_steps=2)
    assert phases["actor"], "an actor update happened"
    assert not any(phases["actor"]), f"actor loss reached the shared extractor: {phases}"
    assert all(phases["critic"]), f"critic loss must train the shared extractor: {phases}"
    assert any(not th.equal(b, p) for b, p in zip(before, extractor.parameters(), strict=True))


@pytest.mark.parametrize("name", list(ALGOS))
def test_stock_sb3_trains_shared_extractor_with_actor_loss(
    name: str, make_dict_env: Callable[..., Any]
) -> None:
    """Stock SB3 blocks the *critic* gradient instead (see sumo_rl_drive.algos.common.policies)."""
    model = build(name, make_dict_env(continuous=True), thesis_routing=False)
    phases = record_phases(model, gradient_steps=2)
    assert phases["actor"] and all(phases["actor"])
    assert not any(phases["critic"])


def test_policy_table_and_defaults(make_dict_env: Callable[..., Any]) -> None:
    assert {
        "ddpg": SharedExtractorTD3Policy,
        "td3": SharedExtractorTD3Policy,
        "sac": SharedExtractorSACPolicy,
        "tqc": SharedExtractorTQCPolicy,
    } == SHARED_EXTRACTOR_POLICIES
    model = SAC(SharedExtractorSACPolicy, make_dict_env(continuous=True), buffer_size=10)
    policy: Any = model.policy
    assert policy.share_features_extractor is True
    assert isinstance(policy.actor.features_extractor, ImageVectorExtractor)
    assert policy.critic.features_extractor is policy.actor.features_extractor
    # The target critic has its own extractor copy.
    assert policy.critic_target.features_extractor is not policy.actor.features_extractor


@pytest.mark.parametrize("name", ["td3", "sac"])
def test_unshared_is_stock_behaviour(name: str, make_dict_env: Callable[..., Any]) -> None:
    policy_kwargs = dict(SMALL_NETS, share_features_extractor=False)
    model = ALGOS[name](
        SHARED_EXTRACTOR_POLICIES[name],
        make_dict_env(continuous=True),
        buffer_size=10,
        policy_kwargs=policy_kwargs,
    )
    policy: Any = model.policy
    assert policy.critic.features_extractor is not policy.actor.features_extractor
    assert policy.actor.detach_features is False
    actor_opt_params = {id(p) for g in policy.actor.optimizer.param_groups for p in g["params"]}
    assert {id(p) for p in policy.actor.features_extractor.parameters()} <= actor_opt_params
