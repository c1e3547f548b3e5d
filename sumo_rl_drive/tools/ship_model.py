"""Ship a run's final model as the package's trained policy of its task (``models/<task>/``).

``sumo-rl-drive models ship RUN_DIR`` (or ``python -m sumo_rl_drive.tools.ship_model RUN_DIR``):

1. reads the run's final model (or the checkpoint ``--step``) and its observation statistics;
2. evaluates it with the deterministic policy on the fixed evaluation seeds, and the task's
   baseline controller on the same seeds (a student's teacher too, where it is the baseline);
3. refuses, naming what is missing, when the evaluation misses the task's threshold
   (:data:`sumo_rl_drive.experiments.pretrained.THRESHOLDS`);
4. writes ``models/<task>/``: the model with its optimiser state emptied and without replay
   buffer (a policy to act with, not a run to resume: the run folder resumes), the statistics,
   the run's ``config.yaml``, ``result.json`` and the model card ``README.md``.

It replaces what was shipped for the task before.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import tempfile
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import torch
import yaml

from sumo_rl_drive.algos.common.threads import torch_threads
from sumo_rl_drive.experiments.evaluation import (
    EvalResult,
    eval_seeds,
    evaluate_baseline,
)
from sumo_rl_drive.experiments.policy import RunPolicy, load_run_policy, run_settings
from sumo_rl_drive.experiments.pretrained import (
    CHECK_EPISODES,
    CHECK_STEPS,
    Method,
    PretrainedError,
    check_figures,
    models_dir,
    threshold,
)
from sumo_rl_drive.experiments.provenance import versions
from sumo_rl_drive.experiments.runfiles import RunPaths, write_json

MAX_MODEL_BYTES = 5 * 1024 * 1024
"""Largest model file shipped (the wheel carries every shipped model) [bytes]."""

NAVIGATION_EPISODES = 50
"""Evaluation episodes of a navigation task by default (its success rate is over 50 seeds)."""


@dataclass(frozen=True)
class Shipped:
    """What :func:`ship` wrote."""

    folder: Path
    model_bytes: int
    evaluation: dict[str, Any]
    baseline: dict[str, Any]

    def summary(self) -> str:
        """One line: where it went, its size and its evaluation beside the baseline's."""
        ev = self.evaluation
        return (
            f"shipped {self.folder} ({self.model_bytes / 2**20:.2f} MiB): reward/step "
            f"{ev['mean_reward_per_step']:.3f}, terminations {ev['termination_rate']:.0%}, "
            f"successes {ev['success_rate']:.0%} over {ev['episodes']} episodes (baseline "
            f"{self.baseline['mean_reward_per_step']:.3f})"
        )


def _episodes_json(result: EvalResult) -> list[dict[str, Any]]:
    rows = []
    for e in result.details:
        row = asdict(e)
        row["reward_per_step"] = e.episode_return / max(e.length, 1)
        rows.append(row)
    return rows


def slim_save(policy: RunPolicy, path: Path) -> int:
    """Save ``policy.model`` with its optimisers' state emptied and no replay buffer; the
    file's size [bytes]. The parameters (and so every action) are the model's own."""
    model = policy.model
    for name in model._get_torch_save_params()[0]:
        obj: Any = model
        for part in name.split("."):
            obj = getattr(obj, part, None)
        if isinstance(obj, torch.optim.Optimizer):
            obj.state.clear()
    model.save(path, exclude=["replay_buffer"])
    return path.stat().st_size


def _method(settings: dict[str, Any]) -> Method:
    return "student" if "distill" in settings else "rl"


def retrain_command(settings: dict[str, Any], env_steps: int | None = None) -> str:
    """The ``sumo-rl-drive train`` command line that makes this run again, to ``env_steps``
    (default: the run's budget; a run stopped and shipped earlier trained fewer)."""
    run = settings["run"]
    words = ["sumo-rl-drive", "train", "--task", run["task"], "--algo", run["algo"]]
    words += ["--seed", str(run["seed"])]
    if run.get("hyperparameter_root"):
        words += ["--hyperparameters", str(run["hyperparameter_root"])]
    for key, value in (run.get("overrides") or {}).items():
        words += ["--set", f"{key}={json.dumps(value) if isinstance(value, str) else value}"]
    if run.get("observation", "default") != "default":
        words += ["--observation", run["observation"]]
    if run.get("scenario"):
        words += ["--scenario", str(run["scenario"])]
    if run.get("torch_threads"):
        words += ["--threads", str(run["torch_threads"])]
    words += ["--eval-every", str(run["eval_every"]), "--eval-episodes", str(run["eval_episodes"])]
    if "distill" in settings:
        spec = settings["distill"]
        words += ["--teacher", str(spec["teacher"]), "--labels", str(spec["labels"])]
        words += ["--iterations", str(spec["iterations"])]
        defaults = {"teacher", "labels", "iterations", "finetune_steps"}
        for key, value in spec.items():
            if key not in defaults and value not in (None, [], ()):
                words += ["--distill", f"{key}={value}"]
        if spec.get("finetune_steps"):
            words += ["--finetune-steps", str(spec["finetune_steps"])]
    else:
        words += ["--steps", str(env_steps if env_steps is not None else run["steps"])]
    return " ".join(words)


def _trained_by(paths: RunPaths) -> dict[str, Any] | None:
    """The versions, commit and machine the run started with (its first ``versions.json``
    entry); runs from before the CPU model was recorded get what was (machine and cores)."""
    if not paths.versions.is_file():
        return None
    data = json.loads(paths.versions.read_text())
    first: dict[str, Any] = data[0] if isinstance(data, list) and data else data
    if not first.get("cpu"):
        first["cpu"] = (
            f"{first.get('machine', '?')}, {first.get('processor_count', '?')} cores "
            "(CPU model not recorded)"
        )
    return first


def _shipped_result(paths: RunPaths) -> dict[str, Any] | None:
    """The ``result.json`` of a shipped folder (None for a run folder's own)."""
    if not paths.result.is_file():
        return None
    data: dict[str, Any] = json.loads(paths.result.read_text())
    return data if "evaluation" in data and "method" in data else None


def _training(paths: RunPaths, env_steps: int) -> dict[str, Any]:
    """Training wall time to the shipped model [s] (from the run's evaluations)."""
    out: dict[str, Any] = {"env_steps": env_steps}
    if paths.evaluations.is_file():
        import csv

        with open(paths.evaluations, newline="") as f:
            for row in csv.DictReader(f):
                if int(row["env_steps"]) == env_steps:
                    out["wall_s"] = round(float(row["wall_s"]), 1)
    if paths.result.is_file():
        result = json.loads(paths.result.read_text())
        if "distill" in result and "labels" in result["distill"]:
            out["labels"] = result["distill"]["labels"]
    return out


def model_card(result: dict[str, Any]) -> str:
    """The shipped model's ``README.md``."""
    ev, base = result["evaluation"], result["baseline"]
    seeds = ev["seeds"]
    method = {"rl": "reinforcement learning", "student": "a DAgger student"}[result["method"]]
    train = result["training"]
    budget = f"{train['env_steps']:,} environment steps"
    if "labels" in train:
        budget = f"{train['labels']:,} teacher labels"
    if "wall_s" in train:
        budget += f", {train['wall_s'] / 60:.1f} min of training"
    lines = [
        f"# {result['task']}: {result['algo'].upper()}, {method}",
        "",
        f"- Algorithm: `{result['algo']}`; profile: `{result['profile']}`; method: {method}.",
        f"- Budget: {budget} (seed {result['seed']}); the machine it trained on: "
        f"{(result.get('trained_by') or {}).get('cpu', 'not recorded')}.",
        f"- Evaluation: {ev['episodes']} episodes, env seeds {seeds[0]}-{seeds[-1]}, "
        f"deterministic policy, on {result['evaluated_by']['cpu']}:",
        "",
        "| policy | reward/step | terminations | successes | mean length |",
        "| --- | ---: | ---: | ---: | ---: |",
    ]
    rows = [("this model", ev), ("baseline controller", base)]
    if result.get("teacher") is not None:
        rows.append(("its teacher", result["teacher"]))
    for name, fig in rows:
        lines.append(
            f"| {name} | {fig['mean_reward_per_step']:.3f} | {fig['termination_rate']:.0%} | "
            f"{fig['success_rate']:.0%} | {fig['mean_length']:.0f} |"
        )
    lines += [
        "",
        f"- Threshold ({result['threshold']['method']}): {result['threshold']['text']}. Met.",
        "- One seed on one CPU: torch's kernels differ between CPU types, so the figures on "
        "another CPU may differ (the tests allow for it, docs/models.md).",
        "",
        "Use it:",
        "",
        "```python",
        "import gymnasium as gym",
        "from sumo_rl_drive import pretrained",
        "",
        f'policy = pretrained.load("{result["task"]}")',
        f'env = gym.make("sumo_rl_drive/{result["task"]}", **policy.env_kwargs())',
        "obs, info = env.reset(seed=1000)",
        "action, _ = policy.predict(obs)",
        "```",
        "",
        f"`sumo-rl-drive evaluate --pretrained {result['task']}` prints its table beside the "
        f"baseline; `sumo-rl-drive record --pretrained {result['task']}` makes its video.",
        "",
        "Retrain it (the model file holds no optimiser state, so it does not resume):",
        "",
        "```bash",
        result["retrain"],
        "```",
        "",
    ]
    if result.get("records"):
        lines += [f"The run's records: `{result['records']}`.", ""]
    return "\n".join(lines)


def _slim_config(settings: dict[str, Any]) -> dict[str, Any]:
    out = dict(settings)
    hp = str(out.get("hyperparameter_file", ""))
    if "/train/" in hp:
        out["hyperparameter_file"] = "train/" + hp.split("/train/", 1)[1]
    return out


def ship(
    run: str | os.PathLike[str],
    episodes: int | None = None,
    step: int | None = None,
    root: str | os.PathLike[str] | None = None,
    records: str | None = None,
) -> Shipped:
    """Evaluate the run's model, check it against its task's threshold and write its shipped
    folder under ``root`` (default: the package's ``models/``).

    Args:
        run: the run folder.
        episodes: evaluation episodes (default: the run's own, at least 5; 50 on navigation).
        step: ship the checkpoint at this many environment steps instead of the final model.
        root: where the task folders go.
        records: where the run's records are kept in the docs (named in the card).

    Raises:
        RunFolderError: not a run folder, or no such checkpoint.
        PretrainedError: it misses its threshold (what it misses is listed), or the model file
            is over :data:`MAX_MODEL_BYTES`.
    """
    paths = RunPaths(Path(run))
    settings = run_settings(run)
    policy = load_run_policy(run, step)
    task, method = policy.task, _method(settings)
    rule = threshold(task, method)
    if episodes is None:
        own = int(settings["run"].get("eval_episodes", 5))
        episodes = NAVIGATION_EPISODES if "Navigation" in task else max(own, 5)
    seeds = eval_seeds(episodes)
    threads = torch.get_num_threads()
    t0 = time.perf_counter()
    evaluation = policy.evaluate(seeds)
    baseline = evaluate_baseline(task, seeds, scenario=policy.scenario)
    teacher = None
    if method == "student" and str(settings["distill"]["teacher"]) == "baseline":
        teacher = baseline
    figures, base = evaluation.summary(), baseline.summary()
    problems = rule.problems(figures, base, teacher.summary() if teacher else None)
    if problems:
        raise PretrainedError(
            f"{paths.root}: not shipped, it misses {task}'s {method} threshold "
            f"({rule.describe()}): {'; '.join(problems)}"
        )
    result: dict[str, Any] = {
        "task": task,
        "algo": policy.algo,
        "method": method,
        "profile": settings["run"].get("hyperparameter_root") or "thesis",
        "seed": settings["run"]["seed"],
        "training": _training(paths, policy.env_steps),
        "evaluation": {
            **figures,
            "seeds": list(seeds),
            "per_episode": _episodes_json(evaluation),
            "torch_threads": threads,
        },
        "check": {
            "steps": CHECK_STEPS,
            "episodes": check_figures(policy, eval_seeds(CHECK_EPISODES), CHECK_STEPS),
            "torch_threads": threads,
        },
        "baseline": {**base, "per_episode": _episodes_json(baseline)},
        "teacher": None if teacher is None else teacher.summary(),
        "threshold": {"method": method, "text": rule.describe(), "met": True},
        "trained_by": _trained_by(paths),
        "evaluated_by": {**versions(), "eval_s": 0.0},
        "retrain": retrain_command(settings, None if method == "student" else policy.env_steps),
        "records": records,
        "env_kwargs": policy.env_kwargs(),
    }
    result["evaluated_by"]["eval_s"] = round(time.perf_counter() - t0, 1)
    shipped_before = _shipped_result(paths)
    if shipped_before is not None:  # a shipped folder shipped again: its history is kept
        for key in ("training", "trained_by", "retrain"):
            result[key] = shipped_before[key]
        result["records"] = records or shipped_before.get("records")
    dest_root = Path(root) if root is not None else models_dir()
    dest = dest_root / task
    with tempfile.TemporaryDirectory(dir=dest_root if dest_root.is_dir() else None) as tmp:
        stage = Path(tmp) / task
        stage.mkdir(parents=True)
        size = slim_save(policy, stage / "model.zip")
        if size > MAX_MODEL_BYTES:
            raise PretrainedError(
                f"{paths.root}: the model file is {size / 2**20:.1f} MiB, over the "
                f"{MAX_MODEL_BYTES / 2**20:.0f} MiB a shipped model may have"
            )
        if policy.normalizer is not None:
            source = paths.normalizer if step is None else paths.checkpoint_normalizer(step)
            if step is None and not source.is_file():
                source = paths.checkpoint_normalizer(policy.env_steps)
            shutil.copyfile(source, stage / "vecnormalize.pkl")
        (stage / "config.yaml").write_text(yaml.safe_dump(_slim_config(settings), sort_keys=False))
        write_json(stage / "result.json", result)
        (stage / "README.md").write_text(model_card(result))
        if dest.exists():
            shutil.rmtree(dest)
        dest_root.mkdir(parents=True, exist_ok=True)
        shutil.move(str(stage), dest)
    return Shipped(dest, size, figures, base)


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m sumo_rl_drive.tools.ship_model", description=__doc__
    )
    p.add_argument("run", help="the run folder")
    p.add_argument("--episodes", type=int, help="evaluation episodes (default: see above)")
    p.add_argument("--step", type=int, help="ship this checkpoint instead of the final model")
    p.add_argument("--root", help="where the task folders go (default: the package's models/)")
    p.add_argument("--records", help="where the run's records are in the docs (for the card)")
    p.add_argument("--threads", type=int, default=1, help="torch threads (default 1)")
    a = p.parse_args(argv)
    with torch_threads(a.threads):
        out = ship(a.run, a.episodes, a.step, a.root, a.records)
    print(out.summary())
    return 0


__all__ = [
    "MAX_MODEL_BYTES",
    "Shipped",
    "main",
    "model_card",
    "retrain_command",
    "ship",
    "slim_save",
]

if __name__ == "__main__":
    raise SystemExit(main())
