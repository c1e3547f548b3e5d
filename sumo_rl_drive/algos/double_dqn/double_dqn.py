"""Double DQN (van Hasselt, Guez and Silver, 2016) on top of Stable-Baselines3's DQN.

Paper: https://arxiv.org/abs/1509.06461 (thesis 2.4). DQN's target
``r + gamma * max_a' Q_target(s', a')`` becomes
``r + gamma * Q_target(s', argmax_a' Q_online(s', a'))``: the online network chooses the next
action, the target network evaluates it. Everything else (replay buffer, epsilon-greedy exploration,
target-network updates, Huber loss, gradient clipping, logging, save/load) is SB3's DQN.
"""

from __future__ import annotations

from typing import TypeVar

import numpy as np
import torch as th
from stable_baselines3 import DQN
from stable_baselines3.common.type_aliases import ReplayBufferSamples

__all__ = ["DoubleDQN"]

SelfDoubleDQN = TypeVar("SelfDoubleDQN", bound="DoubleDQN")


class DoubleDQN(DQN):
    """Double DQN: SB3's :class:`~stable_baselines3.DQN` with the double-Q target.

    Same constructor arguments, policies (``MlpPolicy``, ``CnnPolicy``, ``MultiInputPolicy``) and
    defaults as SB3's DQN; only :meth:`train` differs, through :meth:`compute_target_q_values`.
    """

    def compute_target_q_values(self, replay_data: ReplayBufferSamples) -> th.Tensor:
        """Double-Q TD targets for a replay batch, without gradient.

        ``y = r + (1 - done) * discount * Q_target(s', argmax_a' Q_online(s', a'))``, where
        ``discount`` is ``gamma`` (or the n-step discounts of an n-step buffer).

        :param replay_data: a batch sampled from the replay buffer.
        :return: the targets, shape ``(batch, 1)``.
        """
        discounts = replay_data.discounts if replay_data.discounts is not None else self.gamma
        with th.no_grad():
            next_online_q = self.q_net(replay_data.next_observations)
            next_actions = next_online_q.argmax(dim=1, keepdim=True)
            next_target_q = self.q_net_target(replay_data.next_observations)
            next_q_values = th.gather(next_target_q, dim=1, index=next_actions)
            return replay_data.rewards + (1 - replay_data.dones) * discounts * next_q_values

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        """Run ``gradient_steps`` Double-DQN updates (SB3's DQN update with the double-Q target).

        :param gradient_steps: number of gradient steps.
        :param batch_size: mini-batch size.
        """
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)

        losses = []
        for _ in range(gradient_steps):
            replay_data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)  # type: ignore[union-attr]
            target_q_values = self.compute_target_q_values(replay_data)

            current_q_values = self.q_net(replay_data.observations)
            current_q_values = th.gather(current_q_values, dim=1, index=replay_data.actions.long())

            loss = th.nn.functional.smooth_l1_loss(current_q_values, target_q_values)
            losses.append(loss.item())

            self.policy.optimizer.zero_grad()
            loss.backward()
            th.nn.utils.clip_grad_norm_(self.policy.parameters(), self.max_grad_norm)
            self.policy.optimizer.step()

        self._n_updates += gradient_steps
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/loss", np.mean(losses))
