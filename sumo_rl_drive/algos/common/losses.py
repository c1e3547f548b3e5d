r"""Losses shared by the distributional algorithms (thesis 2.9-2.11).

The quantile Huber loss of QR-DQN / IQN / TQC (thesis 2.9.3) is

.. math::

    \rho^\kappa_\tau(u) = |\tau - 1_{\{u < 0\}}| \, \mathcal{L}_\kappa(u),
    \qquad
    \mathcal{L}_\kappa(u) = \begin{cases} u^2 / 2 & |u| \le \kappa \\
                             \kappa (|u| - \kappa / 2) & \text{otherwise} \end{cases}

and, for one transition with current quantiles :math:`\theta_i` at fractions :math:`\tau_i`
(``i = 1..N``) and target samples :math:`y_j` (``j = 1..N'``),

.. math:: L = \sum_{i=1}^{N} \frac{1}{N'} \sum_{j=1}^{N'} \rho^\kappa_{\tau_i}(y_j - \theta_i),

averaged over the batch. sb3-contrib's :func:`sb3_contrib.common.utils.quantile_huber_loss`
implements exactly this for ``kappa = 1`` but, when ``cum_prob`` is omitted, with the *fixed*
QR-DQN midpoints ``(i + 0.5) / N``. Its docstring states a ``(batch_size, n_quantiles)`` shape for
``cum_prob`` in the 2-D case; against the ``(batch, N, N')`` pairwise differences it builds such a
tensor fails to broadcast (or, when ``batch == N == N'``, broadcasts along the wrong axes). The
working shape is ``(batch_size, n_quantiles, 1)``. IQN samples its
fractions per transition, so :func:`sampled_quantile_huber_loss` passes the sampled ``tau`` in that
shape.
"""

from __future__ import annotations

import torch as th
from sb3_contrib.common.utils import quantile_huber_loss

__all__ = ["sampled_quantile_huber_loss"]


def sampled_quantile_huber_loss(
    current_quantiles: th.Tensor,
    target_quantiles: th.Tensor,
    taus: th.Tensor,
) -> th.Tensor:
    """Quantile Huber loss (kappa = 1) at per-sample quantile fractions ``taus``.

    Sums over the current-quantile axis ``i``, averages over the target axis ``j`` and the batch,
    as in the IQN paper (Dabney et al., 2018, eq. 3) and thesis Algorithm 2.7 line 16.

    :param current_quantiles: ``theta(s, a, tau_i)``, shape ``(batch, N)``.
    :param target_quantiles: TD targets ``y_j``, shape ``(batch, N')`` (no gradient expected).
    :param taus: the fractions ``tau_i`` at which ``current_quantiles`` were evaluated,
        shape ``(batch, N)``.
    :return: the scalar loss.
    """
    if current_quantiles.ndim != 2 or target_quantiles.ndim != 2:
        raise ValueError(
            "current_quantiles and target_quantiles must be (batch, N) and (batch, N'), got "
            f"{tuple(current_quantiles.shape)} and {tuple(target_quantiles.shape)}"
        )
    if taus.shape != current_quantiles.shape:
        raise ValueError(
            f"taus must have the shape of current_quantiles {tuple(current_quantiles.shape)}, "
            f"got {tuple(taus.shape)}"
        )
    return quantile_huber_loss(
        current_quantiles,
        target_quantiles,
        cum_prob=taus.unsqueeze(-1),
        sum_over_quantiles=True,
    )
