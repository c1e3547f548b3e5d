"""Pretraining the frozen image encoder of the CPU profile (docs/algorithms/pixels-on-cpu.md).

:func:`pretrained_encoder` returns a :class:`~sumo_rl_drive.algos.PixelEncoder`'s weights for a
pixel task, trained once and cached (``$SUMO_RL_DRIVE_CACHE/encoders/``, default
``~/.cache/sumo-rl-drive/encoders/``) under a hash of everything that decides them:

1. :func:`collect_frames` drives the task's baseline controller with Gaussian noise on its
   actions (a different σ per episode, up to ``action_noise``), so that the frames cover the
   off-centre, badly-aimed states a learning agent visits, and stores each observation image
   with the privileged vector of the same step (``env.unwrapped.privileged_observation()``: what
   the image shows, as numbers);
2. :func:`fit_encoder` trains the encoder with a linear head to predict the standardised
   privileged vector (``target="privileged"``), or with a transposed-convolution decoder to
   reconstruct the image (``target="autoencoder"``), on 90 % of the frames, and reports the
   held-out 10 %'s loss and, for the privileged target, R² per feature.

Every random draw comes from the given seed; with one torch thread the weights are
bit-identical from run to run.
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import torch as th
from torch import nn

from sumo_rl_drive.algos import PixelEncoder
from sumo_rl_drive.envs import env_id
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.algo_configs import EncoderSpec

CACHE_ENV = "SUMO_RL_DRIVE_CACHE"
"""Environment variable that replaces the cache folder (default ``~/.cache/sumo-rl-drive``)."""
FORMAT = 1
"""Version of the cached file's layout and of the pretraining procedure (part of the hash)."""


class EncoderError(SumoRlDriveError, ValueError):
    """A task that has no image, or one whose env gives no privileged observation."""


@dataclass(frozen=True)
class EncoderArtifact:
    """A pretrained encoder: its weights, what made them, and how well they fit."""

    state_dict: dict[str, th.Tensor]
    meta: dict[str, Any]
    path: Path


def cache_dir() -> Path:
    """The cache folder: ``$SUMO_RL_DRIVE_CACHE`` or ``~/.cache/sumo-rl-drive``."""
    env = os.environ.get(CACHE_ENV)
    return Path(env) if env else Path.home() / ".cache" / "sumo-rl-drive"


def encoder_key(
    task: str, spec: EncoderSpec, seed: int, scenario_file: str | os.PathLike[str] | None = None
) -> str:
    """The hash of everything that decides the weights (12 hex digits): the task's scenario
    (``scenario_file`` or the bundled one: its map, view, traffic, obstacles; a changed
    scenario pretrains anew), the spec, the seed."""
    source = scenario_path(task) if scenario_file is None else Path(scenario_file)
    scenario = load_scenario(source, check_network=False).model_dump(mode="json")
    text = json.dumps(
        {"task": task, "seed": seed, "format": FORMAT, "scenario": scenario, **spec.model_dump()},
        sort_keys=True,
    )
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def collect_frames(
    task: str,
    frames: int,
    seed: int,
    action_noise: float,
    scenario: str | os.PathLike[str] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Observation images and privileged vectors of the noisy baseline on ``task``.

    Args:
        task: a pixel task id.
        frames: how many (image, vector) pairs [frames].
        seed: episode seeds are ``seed * 10_000 + i``; the noise is drawn from ``seed``.
        action_noise: the largest σ of the Gaussian noise on the baseline's actions [action
            units]; each episode draws its σ uniformly from [0, action_noise].
        scenario: a scenario file replacing the task's own (None: the bundled one).

    Returns:
        ``images`` (frames, C, H, W) uint8 and ``targets`` (frames, D) float32.
    """
    from sumo_rl_drive.baselines import make_baseline

    extra: dict[str, Any] = {} if scenario is None else {"scenario": scenario}
    env = gym.make(env_id(task), **extra)
    try:
        space = env.observation_space
        if not isinstance(space, gym.spaces.Dict) or "image" not in space.spaces:
            raise EncoderError(f"{task} observes no image: a pretrained encoder needs a pixel task")
        if not hasattr(env.unwrapped, "privileged_observation"):
            raise EncoderError(f"{task}'s env gives no privileged observation")
        baseline = make_baseline(task)
        rng = np.random.default_rng(seed)
        low, high = env.action_space.low, env.action_space.high  # type: ignore[attr-defined]
        shape = tuple(space.spaces["image"].shape or ())
        images = np.empty((frames, *shape), dtype=np.uint8)
        targets: list[np.ndarray] = []
        episode = 0
        while len(targets) < frames:
            obs, _ = env.reset(seed=seed * 10_000 + episode)
            baseline.reset(env)
            sigma = rng.uniform(0.0, action_noise)
            episode += 1
            done = False
            while not done and len(targets) < frames:
                images[len(targets)] = obs["image"]
                targets.append(np.asarray(env.unwrapped.privileged_observation(), np.float32))
                action = baseline.act(env) + rng.normal(0.0, sigma, size=low.shape)
                obs, _, term, trunc, _ = env.step(np.clip(action, low, high).astype(np.float32))
                done = term or trunc
        return images, np.stack(targets)
    finally:
        env.close()


class _Decoder(nn.Module):
    """Features -> image: the Nature CNN mirrored with transposed convolutions (84 x 84)."""

    def __init__(self, features_dim: int, channels: int) -> None:
        super().__init__()
        self.net = nn.Sequential(
            nn.Linear(features_dim, 64 * 7 * 7),
            nn.ReLU(),
            nn.Unflatten(1, (64, 7, 7)),
            nn.ConvTranspose2d(64, 64, 3, stride=1),
            nn.ReLU(),
            nn.ConvTranspose2d(64, 32, 4, stride=2),
            nn.ReLU(),
            nn.ConvTranspose2d(32, channels, 8, stride=4),
        )

    def forward(self, features: th.Tensor) -> th.Tensor:
        return self.net(features)


def fit_encoder(
    images: np.ndarray,
    targets: np.ndarray,
    spec: EncoderSpec,
    seed: int,
    log: Callable[[str], None] | None = None,
) -> tuple[PixelEncoder, dict[str, Any]]:
    """Train a :class:`PixelEncoder` on the frames (see the module docstring).

    Returns:
        The encoder (eval mode) and its validation metrics.
    """
    th.manual_seed(seed)
    rng = np.random.default_rng(seed)
    n = len(images)
    order = rng.permutation(n)
    n_val = max(1, n // 10)
    val, train = order[:n_val], order[n_val:]
    c, h, w = images.shape[1:]
    encoder = PixelEncoder(c, h, w, spec.features_dim)
    mean = targets[train].mean(axis=0)
    std = np.maximum(targets[train].std(axis=0), 1e-3)
    y = th.as_tensor((targets - mean) / std, dtype=th.float32)
    x = th.as_tensor(images)
    head: nn.Module
    if spec.target == "privileged":
        head = nn.Linear(spec.features_dim, targets.shape[1])
    else:
        head = _Decoder(spec.features_dim, c)

    def loss_of(idx: np.ndarray) -> th.Tensor:
        out = head(encoder(x[idx]))
        goal = y[idx] if spec.target == "privileged" else x[idx].float() / 255.0
        return nn.functional.mse_loss(out, goal)

    params = list(encoder.parameters()) + list(head.parameters())
    optimizer = th.optim.Adam(params, lr=spec.learning_rate)
    for epoch in range(spec.epochs):
        encoder.train()
        perm = train[rng.permutation(len(train))]
        total = 0.0
        for start in range(0, len(perm), spec.batch_size):
            loss = loss_of(perm[start : start + spec.batch_size])
            optimizer.zero_grad()
            loss.backward()
            optimizer.step()
            total += loss.item() * min(spec.batch_size, len(perm) - start)
        if log is not None:
            log(f"encoder epoch {epoch + 1}/{spec.epochs}: train loss {total / len(perm):.4f}")
    encoder.eval()
    with th.no_grad():
        val_losses = [float(loss_of(val[i : i + 512])) for i in range(0, n_val, 512)]
        metrics: dict[str, Any] = {"validation_loss": float(np.mean(val_losses))}
        if spec.target == "privileged":
            pred = th.cat([head(encoder(x[val[i : i + 512]])) for i in range(0, n_val, 512)])
            err = ((pred - y[val]) ** 2).mean(dim=0)
            var = y[val].var(dim=0, unbiased=False)
            # a feature constant over the held-out frames has no R² (None)
            metrics["r2"] = [
                round(float(1.0 - e / v), 4) if v > 1e-6 else None
                for e, v in zip(err, var, strict=True)
            ]
    return encoder, metrics


def probe_r2(
    encoder: PixelEncoder, images: np.ndarray, targets: np.ndarray, seed: int = 0
) -> list[float | None]:
    """R² per feature of a linear probe: least squares from the encoder's features to the
    privileged vector on 90 % of the frames, scored on the other 10 % (None: a feature
    constant there). It tells how much of what the image shows the features keep, whatever
    the encoder was trained for."""
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(images))
    n_val = max(1, len(images) // 10)
    val, train = order[:n_val], order[n_val:]
    feats = np.concatenate(
        [encoder.encode(images[i : i + 512]) for i in range(0, len(images), 512)]
    )
    design = np.hstack([feats, np.ones((len(feats), 1), np.float32)])
    weights, *_ = np.linalg.lstsq(design[train], targets[train], rcond=None)
    pred = design[val] @ weights
    err = ((pred - targets[val]) ** 2).mean(axis=0)
    var = targets[val].var(axis=0)
    return [round(float(1 - e / v), 4) if v > 1e-9 else None for e, v in zip(err, var, strict=True)]


def compare_targets(
    task: str, frames: int = 10_000, epochs: int = 4, seed: int = 0
) -> dict[str, dict[str, Any]]:
    """Both pretraining targets on the same frames: each encoder's linear-probe R² per
    privileged feature (:func:`probe_r2`) and its training time [s] (docs/algorithms/
    pixels-on-cpu.md, "Which target")."""
    images, targets = collect_frames(task, frames, seed, EncoderSpec().action_noise)
    out: dict[str, dict[str, Any]] = {}
    for target in ("privileged", "autoencoder"):
        spec = EncoderSpec(target=target, frames=frames, epochs=epochs)
        start = time.process_time()
        encoder, metrics = fit_encoder(images, targets, spec, seed)
        r2 = probe_r2(encoder, images, targets, seed)
        scored = [v for v in r2 if v is not None]
        out[target] = {
            "cpu_s": round(time.process_time() - start, 1),
            "validation_loss": metrics["validation_loss"],
            "probe_r2": r2,
            "probe_r2_median": float(np.median(scored)) if scored else None,
        }
    return out


def pretrained_encoder(
    task: str,
    spec: EncoderSpec,
    seed: int,
    log: Callable[[str], None] | None = None,
    scenario: str | os.PathLike[str] | None = None,
) -> EncoderArtifact:
    """The encoder of ``task`` pretrained by ``spec`` with ``seed`` (on the frames of
    ``scenario`` where a file replaces the task's own): from the cache, or collected, trained
    and cached now (``meta["wall_s"]`` says how long that took)."""
    key = encoder_key(task, spec, seed, scenario)
    path = cache_dir() / "encoders" / task / f"{spec.target}-{key}.pt"
    if path.is_file():
        data = th.load(path, map_location="cpu", weights_only=False)
        return EncoderArtifact(data["state_dict"], {**data["meta"], "cached": True}, path)
    start = time.perf_counter()
    if log is not None:
        log(f"pretraining the {spec.target} encoder of {task} on {spec.frames:,} frames")
    images, targets = collect_frames(task, spec.frames, seed, spec.action_noise, scenario)
    collected = time.perf_counter() - start
    encoder, metrics = fit_encoder(images, targets, spec, seed, log)
    meta = {
        "task": task,
        "seed": seed,
        "key": key,
        "spec": spec.model_dump(),
        "target_dim": int(targets.shape[1]),
        "collect_s": round(collected, 1),
        "wall_s": round(time.perf_counter() - start, 1),
        "torch_threads": th.get_num_threads(),
        **metrics,
    }
    state = {k: v.detach().clone() for k, v in encoder.state_dict().items()}
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    th.save({"state_dict": state, "meta": meta}, tmp)
    tmp.replace(path)
    return EncoderArtifact(state, {**meta, "cached": False}, path)


__all__ = [
    "CACHE_ENV",
    "EncoderArtifact",
    "EncoderError",
    "cache_dir",
    "collect_frames",
    "compare_targets",
    "encoder_key",
    "fit_encoder",
    "pretrained_encoder",
    "probe_r2",
]
