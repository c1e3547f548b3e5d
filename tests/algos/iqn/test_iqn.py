"""IQN: network structure, loss against a hand computation, acting, training, save/load."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import torch as th
from stable_baselines3.common.logger import configure

from sumo_rl_drive.algos import IQN
from sumo_rl_drive.algos.iqn.policies import CosineEmbedding, IQNNetwork, IQNPolicy


def small_iqn(**kwargs: object) -> IQN:
    params: dict[str, object] = dict(
        learning_starts=10_000,
        buffer_size=1_000,
        batch_size=8,
        policy_kwargs=dict(net_arch=[16]),
        seed=0,
        device="cpu",
    )
    params.update(kwargs)
    return IQN("MlpPolicy", "CartPole-v1", **params)  # type: ignore[arg-type]


def rho(u: float, tau: float, kappa: float = 1.0) -> float:
    """Quantile Huber loss rho_tau^kappa(u) = |tau - 1{u < 0}| * L_kappa(u) (thesis 2.9.3)."""
    huber = 0.5 * u * u if abs(u) <= kappa else kappa * (abs(u) - 0.5 * kappa)
    return abs(tau - (1.0 if u < 0 else 0.0)) * huber


def test_defaults() -> None:
    model = small_iqn()
    assert (model.n_quantiles, model.n_target_quantiles) == (64, 64)
    assert (model.n_action_quantiles, model.n_cos) == (32, 64)
    assert model.double_q is True
    assert isinstance(model.policy, IQNPolicy)
    assert model.quantile_net.n_cos == 64
    assert model.quantile_net.n_action_quantiles == 32
    with pytest.raises(ValueError):
        small_iqn(policy_kwargs=dict(n_cos=8))


def test_cosine_embedding_formula() -> None:
    embedding = CosineEmbedding(n_cos=64, embedding_dim=5)
    taus = th.rand(3, 7)
    with th.no_grad():
        out = embedding(taus)
    assert out.shape == (3, 7, 5)
    weight = embedding.linear.weight.detach()
    bias = embedding.linear.bias.detach()
    b, k, j = 1, 4, 2
    pre = sum(math.cos(math.pi * i * float(taus[b, k])) * float(weight[j, i]) for i in range(64))
    assert float(out[b, k, j]) == pytest.approx(max(0.0, pre + float(bias[j])), abs=1e-5)


def test_network_is_head_of_state_times_tau_embedding() -> None:
    net = small_iqn().quantile_net
    assert isinstance(net, IQNNetwork)
    obs = th.randn(4, 4)
    taus = th.rand(4, 6)
    out = net(obs, taus)
    assert out.shape == (4, 6, 2)
    with th.no_grad():
        psi = net.state_net(net.extract_features(obs, net.features_extractor))
        manual = net.head(psi.unsqueeze(1) * net.tau_embedding(taus))
    assert th.allclose(out, manual)
    # The state embedding is the extractor output itself by default (thesis: d' = d + dim S2).
    assert net.embedding_dim == 4 and len(net.state_net) == 0


@pytest.mark.parametrize("double_q", [True, False])
def test_loss_matches_hand_computation(double_q: bool) -> None:
    model = small_iqn(n_quantiles=3, n_target_quantiles=4, n_action_quantiles=5, double_q=double_q)
    model.learn(200)  # collect transitions only
    # Make target and online networks differ so the double-Q choice matters.
    with th.no_grad():
        for param in model.quantile_net.parameters():
            param.add_(0.3 * th.randn_like(param))
    replay_data = model.replay_buffer.sample(6)  # type: ignore[union-attr]
    generator = th.Generator().manual_seed(3)
    taus = th.rand(6, 3, generator=generator)
    target_taus = th.rand(6, 4, generator=generator)
    action_taus = th.rand(6, 5, generator=generator)

    loss = model.compute_loss(replay_data, taus, target_taus, action_taus)

    online, target = model.quantile_net, model.quantile_net_target
    selector = online if double_q else target
    with th.no_grad():
        expected = 0.0
        for b in range(6):
            obs = replay_data.observations[b : b + 1]
            next_obs = replay_data.next_observations[b : b + 1]
            q_next = selector(next_obs, action_taus[b : b + 1])[0].mean(dim=0)
            next_action = int(q_next.argmax())
            next_theta = target(next_obs, target_taus[b : b + 1])[0, :, next_action]
            reward = float(replay_data.rewards[b])
            not_done = 1.0 - float(replay_data.dones[b])
            theta = online(obs, taus[b : b + 1])[0, :, int(replay_data.actions[b])]
            for i in range(3):
                for j in range(4):
                    y_j = reward + not_done * model.gamma * float(next_theta[j])
                    expected += rho(y_j - float(theta[i]), float(taus[b, i])) / 4
        expected /= 6
    assert loss.item() == pytest.approx(expected, rel=1e-5)

    loss.backward()
    assert all(p.grad is None for p in target.parameters())
    assert any(p.grad is not None and p.grad.abs().sum() > 0 for p in online.parameters())


def test_acting_averages_action_quantiles() -> None:
    model = small_iqn()
    net = model.quantile_net
    obs = th.randn(5, 4)
    midpoints = net.midpoint_taus(5, 32)
    assert th.allclose(midpoints[0], (th.arange(32) + 0.5) / 32)
    with th.no_grad():
        expected = net(obs, midpoints).mean(dim=1).argmax(dim=1)
        assert th.equal(net._predict(obs, deterministic=True), expected)
        # Deterministic acting is reproducible; stochastic acting samples K fractions.
        assert th.equal(net._predict(obs, deterministic=True), expected)
    sampled = net.sample_taus(5, 32)
    assert sampled.shape == (5, 32) and (sampled >= 0).all() and (sampled <= 1).all()


def test_train_updates_and_logs(tmp_path: Path) -> None:
    model = small_iqn(learning_starts=100, target_update_interval=50)
    model.set_logger(configure(str(tmp_path), ["csv"]))
    before = [p.detach().clone() for p in model.quantile_net.parameters()]
    model.learn(300, log_interval=1)
    assert model._n_updates > 0
    after = model.quantile_net.parameters()
    assert any(not th.equal(b, p) for b, p in zip(before, after, strict=True))
    header = (tmp_path / "progress.csv").read_text().splitlines()[0].split(",")
    assert "train/loss" in header


def test_save_load_identical_predictions(tmp_path: Path) -> None:
    model = small_iqn(learning_starts=50, n_quantiles=8, n_target_quantiles=8, double_q=False)
    model.learn(200)
    model.save(tmp_path / "iqn")
    loaded = IQN.load(tmp_path / "iqn", device="cpu")
    assert type(loaded) is IQN
    assert (loaded.n_quantiles, loaded.n_target_quantiles, loaded.double_q) == (8, 8, False)
    assert loaded.quantile_net.n_cos == 64
    observations = np.random.default_rng(0).normal(size=(64, 4)).astype(np.float32)
    actions, _ = model.predict(observations, deterministic=True)
    loaded_actions, _ = loaded.predict(observations, deterministic=True)
    np.testing.assert_array_equal(actions, loaded_actions)
    taus = th.rand(64, 10)
    with th.no_grad():
        obs_t = th.as_tensor(observations)
        assert th.equal(model.quantile_net(obs_t, taus), loaded.quantile_net(obs_t, taus))
