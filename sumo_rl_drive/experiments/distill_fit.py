"""The student of a distillation run (:mod:`sumo_rl_drive.experiments.distill`): the DAgger
collection that labels the states it visits with the teacher's action (:func:`collect`), the
supervised training of its networks (:func:`fit_student`, :func:`sync_targets`), and the
replay buffer pre-filled with the collected transitions for RL fine-tuning (:func:`prefill`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from typing import Any

import gymnasium as gym
import numpy as np

from sumo_rl_drive.algos import DISCRETE_ALGORITHMS
from sumo_rl_drive.envs.actions import ActionSpec
from sumo_rl_drive.experiments.distill_data import Dataset, nearest_discrete
from sumo_rl_drive.experiments.distill_spec import DistillError, DistillSpec
from sumo_rl_drive.experiments.teachers import Teacher, current_controls

# ---------------------------------------------------------------------- the student


def _policy_net(model: Any, algo: str) -> tuple[Any, Callable[[Any], Any]]:
    """The module the student's supervised loss trains, and ``forward(obs) -> output``: the
    deterministic action of an actor-critic, the Q-values (logits) of a Q-learner."""
    policy = model.policy
    if algo in ("sac", "tqc"):
        return policy.actor, lambda obs: policy.actor(obs, deterministic=True)
    if algo in ("td3", "ddpg"):
        return policy.actor, lambda obs: policy.actor(obs)
    if algo in ("dqn", "double_dqn"):
        return policy.q_net, lambda obs: policy.q_net(obs)
    if algo == "qrdqn":
        return policy.quantile_net, lambda obs: policy.quantile_net(obs).mean(dim=1)
    if algo == "iqn":
        net = policy.quantile_net

        def q_values(obs: Any) -> Any:
            batch = next(iter(obs.values())).shape[0] if isinstance(obs, dict) else obs.shape[0]
            return net.q_values(obs, net.midpoint_taus(batch, net.n_action_quantiles))

        return net, q_values
    raise DistillError(f"no distillation loss for algorithm {algo!r}")


def sync_targets(model: Any) -> None:
    """Copy the trained networks into their target networks."""
    policy = model.policy
    for name in ("actor", "critic", "q_net", "quantile_net"):
        target = getattr(policy, f"{name}_target", None)
        if target is not None:
            target.load_state_dict(getattr(policy, name).state_dict())


def fit_student(
    model: Any, algo: str, data: Dataset, spec: DistillSpec, rng: np.random.Generator
) -> float:
    """Train the student ``spec.epochs`` passes over ``data`` (a fresh Adam; rows drawn
    balanced by label with ``spec.balance``); returns the mean loss of the last epoch's
    batches. The actor's features extractor is trained too: a shared
    extractor that the actor normally reads without gradient (``detach_features``) is
    unfrozen for this."""
    import torch as th
    from torch.nn import functional

    net, forward = _policy_net(model, algo)
    policy = model.policy
    discrete = algo in DISCRETE_ALGORITHMS
    detached = getattr(net, "detach_features", None)
    if detached is not None:
        net.detach_features = False
    optimizer = th.optim.Adam(net.parameters(), lr=spec.learning_rate)
    labels = data.arrays["label"]
    losses: list[float] = []
    policy.set_training_mode(True)
    try:
        for _ in range(spec.epochs):
            losses = []
            for index in data.batches(spec.batch_size, rng, spec.balance):
                obs, _ = policy.obs_to_tensor(data.observations(index))
                target = th.as_tensor(labels[index], device=policy.device)
                out = forward(obs)
                loss = (functional.cross_entropy if discrete else functional.mse_loss)(out, target)
                optimizer.zero_grad()
                loss.backward()
                optimizer.step()
                losses.append(float(loss.detach()))
    finally:
        policy.set_training_mode(False)
        if detached is not None:
            net.detach_features = detached
    sync_targets(model)
    return float(np.mean(losses)) if losses else float("nan")


# ---------------------------------------------------------------------- DAgger collection


@dataclasses.dataclass
class Collection:
    """What one iteration's collection gave."""

    rows: list[dict[str, Any]]
    teacher_share: float
    episodes: int


def collect(
    env: gym.Env[Any, Any],
    teacher: Teacher,
    student: Callable[[Any], Any] | None,
    n: int,
    beta: float,
    iteration: int,
    rng: np.random.Generator,
    episode_steps: int,
) -> Collection:
    """Drive ``n`` steps of ``env`` (the student's env), labelling each state with the teacher.

    At each step the teacher's action (for a discrete env: the nearest discrete action) is
    executed with probability ``beta``, else ``student(obs)`` (none: the teacher always).
    Episodes start with seeds drawn from ``rng`` (at least 10,000: never an evaluation seed)
    and are cut after ``episode_steps`` steps.
    """
    spec: ActionSpec = env.unwrapped.action_spec  # type: ignore[attr-defined]
    channels = spec.channels
    table = spec.table if spec.discrete else None
    rows: list[dict[str, Any]] = []
    teacher_steps = 0
    episodes = 0
    obs: Any = None
    length = 0
    while len(rows) < n:
        if obs is None:
            obs, _ = env.reset(seed=int(rng.integers(10_000, 2**31 - 1)))
            teacher.reset(env)
            episodes += 1
            length = 0
        controls = current_controls(env, channels)
        wanted = teacher.act(env, obs)
        label: Any = wanted if table is None else nearest_discrete(table, controls, wanted)
        teacher_drives = True
        action = label
        if student is not None and rng.random() >= beta:
            teacher_drives, action = False, student(obs)
        teacher_steps += int(teacher_drives)
        next_obs, reward, terminated, truncated, _ = env.step(action)
        length += 1
        last = bool(terminated or truncated or length >= episode_steps or len(rows) + 1 == n)
        rows.append(
            {
                "obs": {k: np.array(v) for k, v in obs.items()}
                if isinstance(obs, Mapping)
                else np.array(obs),
                "controls": controls,
                "teacher": wanted,
                "label": label,
                "action": np.asarray(action),
                "reward": float(reward),
                "terminated": bool(terminated),
                "last": last,
                "student_drove": not teacher_drives,
                "iteration": iteration,
            }
        )
        obs = None if last else next_obs
    return Collection(rows, teacher_steps / max(len(rows), 1), episodes)


def student_act(model: Any) -> Callable[[Any], Any]:
    """The student's deterministic action: ``act(obs)``."""

    def act(obs: Any) -> Any:
        action = model.predict(obs, deterministic=True)[0]
        return int(action) if np.ndim(action) == 0 else np.asarray(action, np.float32)

    return act


def iteration_rng(seed: int, iteration: int) -> np.random.Generator:
    """The random generator of DAgger iteration ``iteration``."""
    return np.random.default_rng([seed, iteration, 21])


def prefill(model: Any, data: Dataset) -> int:
    """Add the data set's transitions (executed action, reward, next observation) to the
    model's replay buffer; returns how many were added."""
    buffer = model.replay_buffer
    added = 0
    for row, after in data.transitions():
        obs = data.observations(np.array([row]))
        next_obs = data.observations(np.array([after]))
        action = data.arrays["action"][row : row + 1]
        done = np.array([bool(data.arrays["terminated"][row])])
        reward = data.arrays["reward"][row : row + 1]
        buffer.add(obs, next_obs, action, reward, done, [{"TimeLimit.truncated": False}])
        added += 1
    return added


__all__ = [
    "Collection",
    "collect",
    "fit_student",
    "iteration_rng",
    "prefill",
    "student_act",
    "sync_targets",
]
