"""sampled_quantile_huber_loss against an explicit loop over the quantile Huber formula."""

from __future__ import annotations

import numpy as np
import pytest
import torch as th

from sumo_rl_drive.algos import sampled_quantile_huber_loss


def rho(u: float, tau: float, kappa: float = 1.0) -> float:
    """Quantile Huber loss rho_tau^kappa(u) = |tau - 1{u < 0}| * L_kappa(u)."""
    huber = 0.5 * u * u if abs(u) <= kappa else kappa * (abs(u) - 0.5 * kappa)
    return abs(tau - (1.0 if u < 0 else 0.0)) * huber


def hand_loss(current: np.ndarray, target: np.ndarray, taus: np.ndarray) -> float:
    """(1/B) sum_b sum_i (1/N') sum_j rho_{tau_bi}(target_bj - current_bi)."""
    batch, n, n_target = current.shape[0], current.shape[1], target.shape[1]
    total = 0.0
    for b in range(batch):
        for i in range(n):
            for j in range(n_target):
                total += rho(target[b, j] - current[b, i], taus[b, i]) / n_target
    return total / batch


def test_matches_hand_computation() -> None:
    generator = th.Generator().manual_seed(0)
    current = 3.0 * th.randn(3, 4, generator=generator)
    target = 3.0 * th.randn(3, 5, generator=generator)
    taus = th.rand(3, 4, generator=generator)
    # Both branches of the Huber loss occur.
    deltas = (target.unsqueeze(1) - current.unsqueeze(2)).abs()
    assert (deltas < 1).any() and (deltas > 1).any()
    loss = sampled_quantile_huber_loss(current, target, taus)
    expected = hand_loss(current.numpy(), target.numpy(), taus.numpy())
    assert float(loss) == pytest.approx(expected, rel=1e-5)


def test_gradient_only_through_current_quantiles() -> None:
    current = th.randn(2, 3, requires_grad=True)
    target = th.randn(2, 4)
    loss = sampled_quantile_huber_loss(current, target, th.rand(2, 3))
    loss.backward()
    assert current.grad is not None and current.grad.abs().sum() > 0


def test_shape_checks() -> None:
    with pytest.raises(ValueError):
        sampled_quantile_huber_loss(th.zeros(2, 3), th.zeros(2, 4), th.zeros(2, 4))
    with pytest.raises(ValueError):
        sampled_quantile_huber_loss(th.zeros(2, 3, 1), th.zeros(2, 4), th.zeros(2, 3))
