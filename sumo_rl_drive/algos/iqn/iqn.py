"""Implicit Quantile Networks (Dabney, Ostrovski, Silver and Munos, 2018) on the SB3 code base.

Paper: https://arxiv.org/abs/1806.06923 (thesis 2.10, Algorithm 2.7).

``IQN`` subclasses sb3-contrib's :class:`~sb3_contrib.QRDQN`, the nearest existing algorithm: same
replay buffer, epsilon-greedy ``predict``, target-network update in ``_on_step`` (the networks keep
QR-DQN's attribute names ``quantile_net`` / ``quantile_net_target``), Adam with ``eps = 0.01 /
batch_size`` (the QR-DQN/IQN papers' setting), logging and save/load. It replaces the policy (an
:class:`~sumo_rl_drive.algos.iqn.policies.IQNPolicy`, whose network takes sampled fractions) and
the update:

1. ``a'_i = argmax_a mean_k theta(s'_i, a, tau~_k)`` over ``K = n_action_quantiles`` sampled
   fractions, with the online network when ``double_q=True`` (default; thesis Algorithm 2.7 line
   13 writes the online parameters phi) or the target network when ``double_q=False`` (the IQN
   paper's Algorithm 1 and Dopamine's default, which SB3's QR-DQN also follows);
2. targets ``y_ij = r_i + (1 - done_i) * gamma * theta_target(s'_i, a'_i, tau'_j)`` for
   ``N' = n_target_quantiles`` sampled ``tau'``;
3. current quantiles ``theta(s_i, a_i, tau_k)`` for ``N = n_quantiles`` sampled ``tau``;
4. quantile Huber loss with kappa = 1, summed over ``k``, averaged over ``j`` and the batch
   (:func:`~sumo_rl_drive.algos.common.losses.sampled_quantile_huber_loss`, i.e. sb3-contrib's
   ``quantile_huber_loss`` given the sampled fractions).

All fractions are drawn independently per transition from torch's global generator (seeded by SB3).
"""

from __future__ import annotations

from typing import Any, ClassVar, TypeVar

import numpy as np
import torch as th
from sb3_contrib import QRDQN
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.type_aliases import (
    GymEnv,
    MaybeCallback,
    ReplayBufferSamples,
    Schedule,
)

from sumo_rl_drive.algos.common.losses import sampled_quantile_huber_loss
from sumo_rl_drive.algos.iqn.policies import (
    CnnPolicy,
    IQNNetwork,
    IQNPolicy,
    MlpPolicy,
    MultiInputPolicy,
)

__all__ = ["IQN"]

SelfIQN = TypeVar("SelfIQN", bound="IQN")


class IQN(QRDQN):
    """Implicit Quantile Networks (IQN).

    Arguments are those of :class:`~sb3_contrib.QRDQN` (same defaults, tuned for Atari in the
    papers) plus:

    :param n_quantiles: number ``N`` (thesis ``m``) of fractions ``tau`` sampled for the current
        quantiles in the loss (default 64).
    :param n_target_quantiles: number ``N'`` (thesis ``m'``) of fractions ``tau'`` sampled for the
        target quantiles (default 64).
    :param n_action_quantiles: number ``K`` (thesis ``m~``) of fractions averaged to act and to
        choose the target action (default 32); passed to the policy.
    :param n_cos: number of cosines of the fraction embedding (default 64); passed to the policy.
    :param double_q: choose the target action with the online network (thesis Algorithm 2.7) instead
        of the target network (IQN paper / Dopamine default).

    ``n_action_quantiles`` and ``n_cos`` must not also be given in ``policy_kwargs``.
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {
        "MlpPolicy": MlpPolicy,
        "CnnPolicy": CnnPolicy,
        "MultiInputPolicy": MultiInputPolicy,
    }
    quantile_net: IQNNetwork  # type: ignore[assignment]
    quantile_net_target: IQNNetwork  # type: ignore[assignment]
    policy: IQNPolicy  # type: ignore[assignment]

    def __init__(
        self,
        policy: str | type[IQNPolicy],
        env: GymEnv | str,
        learning_rate: float | Schedule = 5e-5,
        buffer_size: int = 1_000_000,
        learning_starts: int = 100,
        batch_size: int = 32,
        tau: float = 1.0,
        gamma: float = 0.99,
        train_freq: int | tuple[int, str] = 4,
        gradient_steps: int = 1,
        replay_buffer_class: type[ReplayBuffer] | None = None,
        replay_buffer_kwargs: dict[str, Any] | None = None,
        optimize_memory_usage: bool = False,
        n_steps: int = 1,
        target_update_interval: int = 10000,
        exploration_fraction: float = 0.005,
        exploration_initial_eps: float = 1.0,
        exploration_final_eps: float = 0.01,
        max_grad_norm: float | None = None,
        n_quantiles: int = 64,
        n_target_quantiles: int = 64,
        n_action_quantiles: int = 32,
        n_cos: int = 64,
        double_q: bool = True,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "auto",
        _init_setup_model: bool = True,
    ) -> None:
        for name, value in (
            ("n_quantiles", n_quantiles),
            ("n_target_quantiles", n_target_quantiles),
            ("n_action_quantiles", n_action_quantiles),
            ("n_cos", n_cos),
        ):
            if value < 1:
                raise ValueError(f"{name} must be >= 1, got {value}")
        merged_policy_kwargs = dict(policy_kwargs or {})
        for name in ("n_action_quantiles", "n_cos"):
            if name in merged_policy_kwargs:
                raise ValueError(f"pass {name} to IQN(...) directly, not in policy_kwargs")
        merged_policy_kwargs.update(n_action_quantiles=n_action_quantiles, n_cos=n_cos)
        super().__init__(
            policy,  # type: ignore[arg-type]
            env,
            learning_rate=learning_rate,
            buffer_size=buffer_size,
            learning_starts=learning_starts,
            batch_size=batch_size,
            tau=tau,
            gamma=gamma,
            train_freq=train_freq,
            gradient_steps=gradient_steps,
            replay_buffer_class=replay_buffer_class,
            replay_buffer_kwargs=replay_buffer_kwargs,
            optimize_memory_usage=optimize_memory_usage,
            n_steps=n_steps,
            target_update_interval=target_update_interval,
            exploration_fraction=exploration_fraction,
            exploration_initial_eps=exploration_initial_eps,
            exploration_final_eps=exploration_final_eps,
            max_grad_norm=max_grad_norm,
            stats_window_size=stats_window_size,
            tensorboard_log=tensorboard_log,
            policy_kwargs=merged_policy_kwargs,
            verbose=verbose,
            seed=seed,
            device=device,
            _init_setup_model=False,
        )
        self.n_quantiles = n_quantiles
        self.n_target_quantiles = n_target_quantiles
        self.n_action_quantiles = n_action_quantiles
        self.n_cos = n_cos
        self.double_q = double_q
        if _init_setup_model:
            self._setup_model()

    def _create_aliases(self) -> None:
        # QRDQN's version also copies ``policy.n_quantiles``; IQN's n_quantiles is a training
        # hyperparameter of the algorithm, not a property of the network.
        self.quantile_net = self.policy.quantile_net
        self.quantile_net_target = self.policy.quantile_net_target

    def compute_loss(
        self,
        replay_data: ReplayBufferSamples,
        taus: th.Tensor | None = None,
        target_taus: th.Tensor | None = None,
        action_taus: th.Tensor | None = None,
    ) -> th.Tensor:
        """IQN loss of one replay batch (thesis Algorithm 2.7 lines 13-16).

        The fractions are sampled when not given (the given ones let tests fix them).

        :param replay_data: a replay batch.
        :param taus: ``(batch, n_quantiles)`` fractions of the current quantiles.
        :param target_taus: ``(batch, n_target_quantiles)`` fractions of the target quantiles.
        :param action_taus: ``(batch, n_action_quantiles)`` fractions of the target-action argmax.
        :return: the scalar loss (with gradient into the online network).
        """
        batch_size = replay_data.rewards.shape[0]
        discounts = replay_data.discounts if replay_data.discounts is not None else self.gamma
        if taus is None:
            taus = self.quantile_net.sample_taus(batch_size, self.n_quantiles)
        if target_taus is None:
            target_taus = self.quantile_net.sample_taus(batch_size, self.n_target_quantiles)
        if action_taus is None:
            action_taus = self.quantile_net.sample_taus(batch_size, self.n_action_quantiles)

        with th.no_grad():
            selector = self.quantile_net if self.double_q else self.quantile_net_target
            next_actions = selector.q_values(replay_data.next_observations, action_taus).argmax(
                dim=1
            )
            next_quantiles = self.quantile_net_target(replay_data.next_observations, target_taus)
            index = next_actions.view(-1, 1, 1).expand(-1, next_quantiles.shape[1], 1)
            next_quantiles = next_quantiles.gather(dim=2, index=index).squeeze(dim=2)
            target_quantiles = (
                replay_data.rewards + (1 - replay_data.dones) * discounts * next_quantiles
            )

        current_quantiles = self.quantile_net(replay_data.observations, taus)
        actions = (
            replay_data.actions.long().view(-1, 1, 1).expand(-1, current_quantiles.shape[1], 1)
        )
        current_quantiles = current_quantiles.gather(dim=2, index=actions).squeeze(dim=2)
        return sampled_quantile_huber_loss(current_quantiles, target_quantiles, taus)

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        """Run ``gradient_steps`` IQN updates.

        :param gradient_steps: number of gradient steps.
        :param batch_size: mini-batch size.
        """
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)

        losses = []
        for _ in range(gradient_steps):
            replay_data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)  # type: ignore[union-attr]
            loss = self.compute_loss(replay_data)
            losses.append(loss.item())

            self.policy.optimizer.zero_grad()
            loss.backward()
            if self.max_grad_norm is not None:
                th.nn.utils.clip_grad_norm_(self.policy.parameters(), self.max_grad_norm)
            self.policy.optimizer.step()

        self._n_updates += gradient_steps
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/loss", np.mean(losses))

    def learn(
        self: SelfIQN,
        total_timesteps: int,
        callback: MaybeCallback = None,
        log_interval: int = 4,
        tb_log_name: str = "IQN",
        reset_num_timesteps: bool = True,
        progress_bar: bool = False,
    ) -> SelfIQN:
        """Train the agent (SB3's ``learn``; only the default TensorBoard run name differs).

        :param total_timesteps: number of environment steps.
        :param callback: SB3 callback(s).
        :param log_interval: episodes between log dumps.
        :param tb_log_name: TensorBoard run name.
        :param reset_num_timesteps: whether to reset the step counter.
        :param progress_bar: show a progress bar.
        :return: the trained model.
        """
        return super().learn(
            total_timesteps=total_timesteps,
            callback=callback,
            log_interval=log_interval,
            tb_log_name=tb_log_name,
            reset_num_timesteps=reset_num_timesteps,
            progress_bar=progress_bar,
        )
