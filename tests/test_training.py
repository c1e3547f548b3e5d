"""Smoke run of the main job with a tiny budget: train, save, reload, evaluate."""

from __future__ import annotations

import json
from pathlib import Path

from stable_baselines3 import SAC

from sumo_rl_drive.training import SACSettings, train


def test_train_save_evaluate(tmp_path: Path) -> None:
    settings = SACSettings(learning_starts=100, buffer_size=1000, batch_size=32, net_arch=(32,))
    result = train(
        "LaneKeeping-v0", steps=300, seed=0, out_dir=tmp_path, progress=False,
        evaluate=False, settings=settings,
    )  # fmt: skip
    model = SAC.load(result.model_path, device="cpu")
    assert model.num_timesteps == 300
    saved = json.loads((Path(result.model_path).parent / "result.json").read_text())
    assert saved["steps"] == 300 and saved["task"] == "LaneKeeping-v0"
    monitor = (Path(result.model_path).parent / "monitor.csv").read_text().splitlines()
    assert monitor[0].startswith("#") and "r,l,t" in monitor[1]


def test_evaluate_a_discrete_model() -> None:
    import gymnasium as gym

    from sumo_rl_drive.algos import DoubleDQN
    from sumo_rl_drive.training import evaluate_model

    env = gym.make("sumo_rl_drive/CruiseControl-v0", action_type="discrete")
    model = DoubleDQN("MlpPolicy", env, buffer_size=100, learning_starts=10, seed=0)
    result = evaluate_model(model, "CruiseControl-v0", seeds=(0,))
    env.close()
    assert result.episodes == 1 and result.lengths == [280]
