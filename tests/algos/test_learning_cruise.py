"""Slow learning check: IQN is at least as good as QR-DQN on CruiseControl-v0 (discrete).

Both train through the experiment runner (:func:`sumo_rl_drive.experiments.train_run`, as
``sumo-rl-drive train`` does) from their hyperparameter files
(``train/CruiseControl-v0/{iqn,qrdqn}.yaml``), with the same seeds and the same budget of 30,000
steps. The files' schedule is meant for runs of 10^6 steps (at their learning rate of 5e-5 neither
algorithm moves in 30,000 steps), so both get the same four short-budget overrides: learning rate
1e-3, learning from step 1,000, the target network copied every 1,000 steps and ε decayed over the
first 20 % of the run. Evaluation: the run's checkpoints at step 0 and at the end, the
deterministic policy on the five fixed seeds 1000-1004, mean reward per step (rewards are in
[0, 1]; the PID baseline reaches 0.80), averaged over three training seeds: single runs of either
algorithm swing by more than the gap between them.

The measured figures are in ``docs/algorithms/hyperparameters.md``. Run with
``pytest -m slow tests/algos/test_learning_cruise.py -s`` (about 15 minutes on two cores).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from sumo_rl_drive.experiments import RunSpec, train_run
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv

TASK = "CruiseControl-v0"
STEPS = 30_000
SEEDS = (0, 1, 2)
SHORT_BUDGET: dict[str, Any] = {
    "learning_rate": 1e-3,
    "learning_starts": 1_000,
    "target_update_interval": 1_000,
    "exploration_fraction": 0.2,
}


@pytest.mark.slow
@pytest.mark.timeout(3600)
def test_iqn_at_least_as_good_as_qrdqn_on_cruise_control(tmp_path: Path) -> None:
    means = {}
    for algo in ("qrdqn", "iqn"):
        after_seeds = []
        for seed in SEEDS:
            spec = RunSpec(
                task=TASK, algo=algo, seed=seed, steps=STEPS, eval_every=STEPS,
                eval_episodes=5, overrides=SHORT_BUDGET, device="cpu", torch_threads=1,
                baseline=False,
            )  # fmt: skip
            result = train_run(spec, tmp_path, progress=False)
            before, last = read_csv(RunPaths(Path(result.folder)).evaluations)
            assert int(last["env_steps"]) == STEPS
            untrained, trained = float(before["reward_per_step"]), result.final["reward_per_step"]
            print(
                f"{algo} seed {seed}: mean reward per step {untrained:.4f} untrained -> "
                f"{trained:.4f} after {STEPS} steps ({result.wall_s:.0f} s); termination rate "
                f"{result.final['termination_rate']:.2f}"
            )
            assert trained > untrained, f"{algo} seed {seed} did not learn"
            after_seeds.append(trained)
        means[algo] = sum(after_seeds) / len(after_seeds)
        print(f"{algo}: mean over seeds {SEEDS}: {means[algo]:.4f}")
    assert means["iqn"] >= means["qrdqn"]
