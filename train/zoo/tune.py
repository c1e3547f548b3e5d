"""rl-zoo3's Optuna search on two (task, algorithm) pairs, then the best settings against our files.

Usage::

    python train/zoo/tune.py --out runs/zoo-tuning          # both studies, then the comparison
    python train/zoo/tune.py --out runs/zoo-tuning --only compare   # the comparison again

For each pair of :data:`STUDIES`: ``sumo-rl-drive zoo optimize --cpu-search`` (rl-zoo3's
``train --optimize-hyperparameters``, its TPE sampler, our file as the base) with the study in
a journal file; then the best trial's settings (rl-zoo3's converter) and our file's are trained
by our runner (``sumo_rl_drive.experiments.run.train_run``) for the same budget and seeds and
evaluated by our evaluation code on the same fixed seeds (1000, 1001, ...). Everything lands
in ``<out>/``: the studies' logs and journals, the run folders and ``comparison.json``
(docs/experiments/zoo.md reports it).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any


@dataclass(frozen=True)
class Study:
    """One search and its comparison."""

    task: str
    algo: str
    trials: int  # Optuna trials
    trial_steps: int  # environment steps per trial
    startup_trials: int  # random trials before TPE
    trial_eval_episodes: int  # rl-zoo3 evaluation episodes at the end of a trial
    trial_eval_max_steps: int  # cap of those episodes [steps]
    compare_steps: int  # environment steps of each comparison run
    compare_seeds: tuple[int, ...]  # training seeds of each setting
    eval_episodes: int  # our fixed-seed evaluation episodes per checkpoint


STUDIES: tuple[Study, ...] = (
    Study("LaneKeeping-v0", "sac", 6, 5_000, 3, 2, 500, 10_000, (0,), 5),
    Study("CruiseControl-v0", "iqn", 8, 4_000, 4, 3, 280, 10_000, (0,), 10),
)
"""Sized for about 35 minutes of search on 2 shared cores; on 2026-12-15 the SAC study took 25
minutes and the IQN study was stopped after 4 trials (21 minutes): docs/experiments/zoo.md."""


def _name(study: Study) -> str:
    return f"{study.task}_{study.algo}"


def optimize(study: Study, out: Path) -> None:
    """rl-zoo3's search for one pair; trials land in ``<out>/<name>.log`` (Optuna journal)."""
    cmd = [
        sys.executable, "-m", "sumo_rl_drive.zoo", "optimize", "--cpu-search",
        "--algo", study.algo, "--env", study.task,
        "-n", str(study.trial_steps), "--n-trials", str(study.trials),
        "--n-startup-trials", str(study.startup_trials), "--n-evaluations", "1",
        "--pruner", "none", "--sampler", "tpe", "--seed", "0", "--num-threads", "1",
        "--eval-episodes", str(study.trial_eval_episodes),
        "--eval-env-kwargs", f"max_episode_steps:{study.trial_eval_max_steps}",
        "--storage", str(out / f"{_name(study)}.log"), "--study-name", _name(study),
        "-f", str(out / "zoo-logs"), "--no-optim-plots",
    ]  # fmt: skip
    print(" ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


def best_settings(study: Study, out: Path) -> tuple[dict[str, Any], float, int]:
    """The best trial's hyperparameters (as our overrides), its value, its number."""
    import optuna
    from rl_zoo3.hyperparams_opt import HYPERPARAMS_CONVERTER

    from sumo_rl_drive.zoo import register

    register()
    storage = optuna.storages.JournalStorage(
        optuna.storages.journal.JournalFileBackend(str(out / f"{_name(study)}.log"))
    )
    best = optuna.load_study(study_name=_name(study), storage=storage).best_trial
    settings = HYPERPARAMS_CONVERTER[study.algo](best.params)
    return settings, float(best.value), best.number


def compare(study: Study, out: Path) -> dict[str, Any]:
    """Our file and the best trial's settings, trained by our runner, evaluated on our seeds."""
    import torch as th

    from sumo_rl_drive.experiments.run import RunSpec, train_run

    th.set_num_threads(1)
    settings, value, number = best_settings(study, out)
    report: dict[str, Any] = {
        "task": study.task,
        "algo": study.algo,
        "study": {"trials": study.trials, "trial_steps": study.trial_steps},
        "best_trial": {"number": number, "value": value, "settings": settings},
        "runs": {},
    }
    for label, overrides in (("ours", {}), ("tuned", settings)):
        for seed in study.compare_seeds:
            spec = RunSpec(
                task=study.task,
                algo=study.algo,
                seed=seed,
                steps=study.compare_steps,
                eval_every=study.compare_steps // 2,
                eval_episodes=study.eval_episodes,
                overrides=overrides,
                baseline=False,
                torch_threads=1,
                keep_checkpoints="last",
            )
            start = time.time()
            result = train_run(spec, out / "runs" / label, resume=True, progress=False)
            folder = spec.folder(out / "runs" / label)
            rows = json.loads((folder / "result.json").read_text())
            report["runs"].setdefault(label, []).append(
                {"seed": seed, "wall_s": round(time.time() - start, 1), "result": rows}
            )
            print(f"{study.task} {study.algo} {label} seed {seed}: {result}", flush=True)
    return report


def main(argv: list[str] | None = None) -> int:
    """Run the searches and the comparison (``--only`` one of them)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("runs/zoo-tuning"))
    parser.add_argument("--only", choices=["optimize", "compare"])
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    if args.only != "compare":
        for study in STUDIES:
            optimize(study, args.out)
    if args.only != "optimize":
        reports = []
        for study in STUDIES:
            reports.append(compare(study, args.out))
            (args.out / "comparison.json").write_text(json.dumps(reports, indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
