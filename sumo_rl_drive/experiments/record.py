"""Pictures and videos of an episode: the agent's observation and the RGB top-down view.

Who drives is a :class:`Driver`: a run's trained policy (:func:`run_driver`, the final model or
a checkpoint, with its observation statistics) or the task's baseline controller
(:func:`baseline_driver`). :func:`video` writes one episode as an mp4 (10 fps, one frame per
0.1 s env step) with a text overlay on every frame; :func:`snapshot` writes PNG pictures of one
moment.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs import env_id
from sumo_rl_drive.errors import ConfigError

FPS = 10
"""Frames per second of a video: one frame per env step of 0.1 s, so it plays in real time."""

HOLD_S = 1.0
"""How long the last frame, with how the episode ended, is held at the end of a video [s]."""

SNAPSHOT_STEPS = 300
"""Steps driven before a snapshot when no number is given."""

TEXT_COLOUR = (255, 255, 255)
"""RGB colour of the overlay text (on a dark box at the top-left corner of the frame)."""

_FONT = cv2.FONT_HERSHEY_SIMPLEX
_SCALE = 0.45
_LINE_H = 18
_PAD = 6


@dataclass(frozen=True)
class Driver:
    """Who drives an episode: a run's policy or the task's baseline controller."""

    task: str
    label: str
    """Shown in the overlay: ``"dqn, 600 steps trained"`` or ``"baseline controller"``."""
    action_type: str
    """``"continuous"`` or ``"discrete"`` (relative control): the env variant it acts on."""
    start: Callable[[gym.Env[Any, Any]], Callable[[Any], Any]]
    """Called after each reset with the env: gives ``act(obs) -> action`` for that episode."""
    env_kwargs: Mapping[str, Any] = field(default_factory=dict)
    """Other arguments of the env it acts in (a privileged policy: ``observation``)."""

    def make_env(self, **kwargs: Any) -> gym.Env[Any, Any]:
        """The task's env with this driver's action type (``kwargs`` go to ``gym.make``)."""
        return gym.make(
            env_id(self.task), action_type=self.action_type, **{**self.env_kwargs, **kwargs}
        )


def check_task(task: str) -> str:
    """The task name without namespace; raises ``ConfigError`` for a task that is not registered."""
    from sumo_rl_drive.envs import ENVS

    name = task.split("/")[-1]
    if name not in ENVS:
        raise ConfigError(f"unknown task {task!r}; known tasks: {', '.join(ENVS)}")
    return name


def baseline_driver(task: str) -> Driver:
    """The task's classical reference controller (continuous actions, privileged state)."""
    from sumo_rl_drive.baselines import make_baseline

    name = check_task(task)
    baseline = make_baseline(name)

    def start(env: gym.Env[Any, Any]) -> Callable[[Any], Any]:
        baseline.reset(env)
        return lambda obs: baseline.act(env)

    return Driver(name, "baseline controller", "continuous", start)


def run_driver(folder: str | os.PathLike[str], step: int | None = None) -> Driver:
    """The deterministic policy of a run folder: its checkpoint at ``step`` environment steps,
    or (``None``) the final model, or the latest checkpoint of a run that has not finished.

    Raises:
        RunFolderError: not a run folder; no such checkpoint (the saved steps are listed).
    """
    from sumo_rl_drive.experiments.policy import load_run_policy

    policy = load_run_policy(folder, step)
    name = check_task(policy.task)
    act = policy.act_fn()
    label = f"{policy.algo}, {policy.env_steps:,} steps trained"
    return Driver(name, label, policy.action_type, lambda env: act, policy.env_kwargs())


def pretrained_driver(task: str) -> Driver:
    """The policy shipped for ``task`` (``sumo_rl_drive.pretrained``).

    Raises:
        PretrainedError: an unknown task or none shipped for it (those shipped are listed).
    """
    from sumo_rl_drive.experiments.pretrained import info, model_dir

    driver = run_driver(model_dir(task))
    method = info(task)["method"]
    return Driver(
        driver.task, f"shipped {driver.label} ({method})", driver.action_type, driver.start,
        driver.env_kwargs,
    )  # fmt: skip


def _as_driver(source: str | Driver) -> Driver:
    return source if isinstance(source, Driver) else baseline_driver(source)


# ---------------------------------------------------------------------------------- overlay
def _instruction_name(code: int) -> str:
    from sumo_rl_drive.sim.routing import Instruction

    try:
        return Instruction(int(code)).name.lower().replace("_", " ")
    except ValueError:
        return f"code {code}"


def overlay_lines(
    header: Sequence[str],
    step: int,
    info: dict[str, Any],
    reward: float | None,
    episode_return: float,
) -> list[str]:
    """The overlay text of one frame, read from the step's ``info``.

    Args:
        header: the first lines (in a video: the task and seed, then who drives).
        step: env steps taken so far (0 at the reset frame).
        info: the ``info`` dict of that step (or of the reset).
        reward: the step's reward (``None`` at the reset frame).
        episode_return: the sum of rewards so far.
    """
    lines = [*header, f"step {step}  ({step / FPS:.1f} s)"]
    speed = f"speed {float(info.get('speed', 0.0)):.1f} km/h"
    if info.get("target_speed") is not None:
        speed += f"   target {float(info['target_speed']):.1f} km/h"
    lines.append(speed)
    if "throttle" in info and "steer" in info:
        lines.append(f"throttle {float(info['throttle']):+.2f}   steer {float(info['steer']):+.3f}")
    if info.get("distance_to_target") is not None:
        lines.append(
            f"instruction: {_instruction_name(info.get('instruction', 0))}"
            f"   target in {float(info['distance_to_target']):.0f} m"
        )
    shown = "-" if reward is None else f"{reward:+.3f}"
    lines.append(f"reward {shown}   return {episode_return:.2f}")
    return lines


def draw_overlay(frame: np.ndarray, lines: Sequence[str]) -> np.ndarray:
    """A copy of an RGB ``frame`` with ``lines`` written on a dark box at the top-left corner."""
    out = frame.copy()
    width = max(cv2.getTextSize(line, _FONT, _SCALE, 1)[0][0] for line in lines) + 2 * _PAD
    height = len(lines) * _LINE_H + _PAD
    x1, y1 = min(width, out.shape[1]), min(height, out.shape[0])
    box = out[:y1, :x1].astype(np.float32)
    out[:y1, :x1] = (box * 0.35).astype(np.uint8)
    for i, line in enumerate(lines):
        y = (i + 1) * _LINE_H
        cv2.putText(out, line, (_PAD, y), _FONT, _SCALE, TEXT_COLOUR, 1, cv2.LINE_AA)
    return out


def _ending(terminated: bool, truncated: bool, info: dict[str, Any], steps: int) -> str:
    if terminated and info.get("is_success"):
        return "success: target reached"
    if terminated:
        why = info.get("collision")
        if why and why != "none":
            return f"terminated: collision ({why})"
        if info.get("off_road"):
            return "terminated: off the road"
        offset = info.get("offset")
        if offset is not None:
            return f"terminated: off the lane centre by {abs(float(offset)):.2f} m"
        return "terminated"
    if truncated:
        return "truncated: time limit"
    return f"stopped after {steps} steps (--steps)"


def _banner(frame: np.ndarray, text: str) -> np.ndarray:
    """``text`` in large letters on a dark band across the bottom of ``frame``."""
    out = frame.copy()
    scale, thick = 0.7, 2
    (w, h), _ = cv2.getTextSize(text, _FONT, scale, thick)
    top = max(out.shape[0] - h - 3 * _PAD, 0)
    out[top:] = (out[top:].astype(np.float32) * 0.35).astype(np.uint8)
    x = max((out.shape[1] - w) // 2, 0)
    cv2.putText(out, text, (x, out.shape[0] - 2 * _PAD), _FONT, scale, TEXT_COLOUR, thick,
                cv2.LINE_AA)  # fmt: skip
    return out


# ---------------------------------------------------------------------------------- video
@dataclass(frozen=True)
class Recording:
    """What :func:`video` wrote."""

    path: Path
    task: str
    driver: str
    seed: int
    steps: int
    """Env steps of the recorded episode."""
    episode_return: float
    terminated: bool
    truncated: bool
    success: bool
    ending: str
    """How it ended, as written on the held frames."""
    frames: int
    """Frames in the file: the reset frame, one per step, and the held frames."""
    size: tuple[int, int]
    """Frame (height, width) [px]."""
    actions: tuple[Any, ...] = ()
    """The driver's action of each step, in order."""


def video(
    source: str | Driver,
    path: str | os.PathLike[str],
    seed: int = 0,
    steps: int | None = None,
    hold_s: float = HOLD_S,
) -> Recording:
    """Record one episode as an mp4 (libx264, :data:`FPS` frames per second).

    The frames are the env's RGB top-down view with the :func:`overlay_lines` overlay: the reset
    frame, one frame per step, then the last frame held ``hold_s`` seconds with how the episode
    ended (``round(hold_s * FPS)`` frames). Needs the ``video`` extra (imageio + imageio-ffmpeg).

    Args:
        source: a :class:`Driver`, or a task name (its baseline controller drives).
        path: the mp4 file (its folder is made).
        seed: the env seed of the episode.
        steps: stop after this many steps (``None``: when the episode ends).
        hold_s: how long the last frame is held [s].
    """
    import imageio.v2 as imageio

    driver = _as_driver(source)
    path = Path(path)
    if steps is not None and steps < 1:
        raise ConfigError(f"steps must be at least 1, got {steps}")
    env = driver.make_env(render_mode="rgb_array")
    try:
        obs, info = env.reset(seed=seed)
        act = driver.start(env)
        path.parent.mkdir(parents=True, exist_ok=True)
        total, n, term, trunc = 0.0, 0, False, False
        actions: list[Any] = []
        frames = 0
        writer: Any
        with imageio.get_writer(str(path), fps=FPS, codec="libx264", quality=7) as writer:
            header = (f"{driver.task}  seed {seed}", driver.label)
            frame = draw_overlay(_render(env), overlay_lines(header, 0, info, None, 0.0))
            writer.append_data(frame)
            frames += 1
            while not (term or trunc) and (steps is None or n < steps):
                action = act(obs)
                actions.append(action)
                obs, reward, term, trunc, info = env.step(action)
                total += float(reward)
                n += 1
                lines = overlay_lines(header, n, info, float(reward), total)
                frame = draw_overlay(_render(env), lines)
                writer.append_data(frame)
                frames += 1
            ending = _ending(bool(term), bool(trunc), info, n)
            last = _banner(frame, ending)
            for _ in range(round(hold_s * FPS)):
                writer.append_data(last)
                frames += 1
        return Recording(
            path=path,
            task=driver.task,
            driver=driver.label,
            seed=seed,
            steps=n,
            episode_return=total,
            terminated=bool(term),
            truncated=bool(trunc),
            success=bool(term) and bool(info.get("is_success", False)),
            ending=ending,
            frames=frames,
            size=(frame.shape[0], frame.shape[1]),
            actions=tuple(actions),
        )
    finally:
        env.close()


def _render(env: gym.Env[Any, Any]) -> np.ndarray:
    frame = env.render()
    assert isinstance(frame, np.ndarray)
    return frame


# ---------------------------------------------------------------------------------- pictures
def snapshot(
    source: str | Driver,
    out_dir: str | os.PathLike[str],
    seed: int = 0,
    steps: int = SNAPSHOT_STEPS,
) -> list[Path]:
    """Drive ``steps`` steps and write the pictures of that moment (no overlay): the
    observation image of a pixel task (as is and enlarged 4x) and the RGB view.

    Args:
        source: a :class:`Driver`, or a task name (its baseline controller drives).
        out_dir: the folder of the PNGs, named ``<task>_obs.png``, ``<task>_obs_x4.png``,
            ``<task>_rgb.png`` (task in lower case without ``-v0``).
        seed: the env seed of the episode.
        steps: steps driven first (fewer where the episode ends before).
    """
    driver = _as_driver(source)
    out_dir = Path(out_dir)
    env = driver.make_env(render_mode="rgb_array")
    try:
        obs, _ = env.reset(seed=seed)
        act = driver.start(env)
        for _ in range(steps):
            obs, _, term, trunc, _ = env.step(act(obs))
            if term or trunc:
                break
        out_dir.mkdir(parents=True, exist_ok=True)
        stem = driver.task.removesuffix("-v0").lower()
        paths = []
        if isinstance(obs, dict):
            image = obs["image"][-1]
            size = (image.shape[1] * 4, image.shape[0] * 4)
            big = cv2.resize(image, size, interpolation=cv2.INTER_NEAREST)
            for name, img in ((f"{stem}_obs.png", image), (f"{stem}_obs_x4.png", big)):
                cv2.imwrite(str(out_dir / name), img)
                paths.append(out_dir / name)
        frame = _render(env)
        cv2.imwrite(str(out_dir / f"{stem}_rgb.png"), frame[:, :, ::-1])
        paths.append(out_dir / f"{stem}_rgb.png")
        return paths
    finally:
        env.close()


__all__ = [
    "FPS",
    "HOLD_S",
    "SNAPSHOT_STEPS",
    "TEXT_COLOUR",
    "Driver",
    "Recording",
    "baseline_driver",
    "check_task",
    "draw_overlay",
    "overlay_lines",
    "pretrained_driver",
    "run_driver",
    "snapshot",
    "video",
]
