"""Pictures and videos of an episode: the agent's observation and the RGB top-down view."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import cv2
import gymnasium as gym
import numpy as np

from sumo_rl_drive.experiments.evaluation import env_id


def _policy(task: str, env: gym.Env[Any, Any], model: Any | None) -> Any:
    if model is not None:
        return lambda obs: model.predict(obs, deterministic=True)[0]
    from sumo_rl_drive.baselines import make_baseline

    baseline = make_baseline(task)
    baseline.reset(env)
    return lambda obs: baseline.act(env)


def snapshot(
    task: str, out_dir: Path, seed: int = 0, steps: int = 300, model: Any | None = None
) -> list[Path]:
    """Drive ``steps`` steps (the model, or the task's baseline controller) and write the
    observation image (as is and enlarged 4x) and the 480x480 RGB view of that moment."""
    env = gym.make(env_id(task), render_mode="rgb_array")
    try:
        obs, _ = env.reset(seed=seed)
        act = _policy(task, env, model)
        for _ in range(steps):
            obs, _, term, trunc, _ = env.step(act(obs))
            if term or trunc:
                break
        out_dir.mkdir(parents=True, exist_ok=True)
        stem = task.split("/")[-1].removesuffix("-v0").lower()
        paths = []
        if isinstance(obs, dict):
            image = obs["image"][-1]
            size = (image.shape[1] * 4, image.shape[0] * 4)
            big = cv2.resize(image, size, interpolation=cv2.INTER_NEAREST)
            for name, img in ((f"{stem}_obs.png", image), (f"{stem}_obs_x4.png", big)):
                cv2.imwrite(str(out_dir / name), img)
                paths.append(out_dir / name)
        frame = env.render()
        assert isinstance(frame, np.ndarray)
        cv2.imwrite(str(out_dir / f"{stem}_rgb.png"), frame[:, :, ::-1])
        paths.append(out_dir / f"{stem}_rgb.png")
        return paths
    finally:
        env.close()


def video(task: str, path: Path, seed: int = 0, steps: int = 600, model: Any | None = None) -> Path:
    """An mp4 of one episode's RGB view (needs the ``video`` extra: imageio + imageio-ffmpeg)."""
    import imageio.v2 as imageio

    env = gym.make(env_id(task), render_mode="rgb_array")
    try:
        obs, _ = env.reset(seed=seed)
        act = _policy(task, env, model)
        path.parent.mkdir(parents=True, exist_ok=True)
        writer: Any
        with imageio.get_writer(str(path), fps=10, codec="libx264", quality=7) as writer:
            writer.append_data(env.render())
            for _ in range(steps):
                obs, _, term, trunc, _ = env.step(act(obs))
                writer.append_data(env.render())
                if term or trunc:
                    break
        return path
    finally:
        env.close()
