"""A study's runs as Ray Tune trials (``sumo-rl-drive study SPEC --ray [ADDRESS]``).

Each unfinished run (the main grid's and the arms', into ``<out>/arms/<arm>/``) is one trial
whose function starts the same ``sumo-rl-drive train ... --resume`` process as the local
runner (libsumo runs one simulation per process, so a trial never imports SUMO itself) and
appends its output to the run's log. A trial asks for the
study's ``resources`` (``cpus``, ``gpus``); a failed trial is started again up to
``max_failures`` times, and, as its command resumes, it continues from the run's last
checkpoint. Runs already finished (``result.json``) are skipped without a trial.

Without an address Ray starts here (``ray.init(num_cpus=...)``); with one it joins that
cluster. On a cluster ``out`` must be a path every node reaches under the same name (a shared
file system): the trials write the run folders there, the driver reads them, and Ray keeps its
own trial folders in ``<out>/.studies/<name>/ray``, never inside a run folder.

Ray is imported only here, inside :func:`run_ray` (the ``scale`` extra).
"""

from __future__ import annotations

import datetime
import json
import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.experiments.local_runner import (
    Counts,
    EventSink,
    RunOutcome,
    StudyReport,
    die_with_parent,
    last_line,
    log_header,
    outcome_of,
    process_env,
    skipped,
)
from sumo_rl_drive.experiments.run import RunError
from sumo_rl_drive.experiments.runfiles import RunPaths
from sumo_rl_drive.experiments.study import StudyError, StudyRun, StudySpec, study_dir

SCALE_HINT = "pip install 'sumo-rl-drive[scale]'"


class RayExtraMissingError(SumoRlDriveError, RuntimeError):
    """Ray Tune (the ``scale`` extra) cannot be imported."""


def _import_ray() -> tuple[Any, Any]:
    try:
        import ray
        from ray import tune
    except ImportError as exc:
        raise RayExtraMissingError(
            f"--ray needs Ray Tune, which is not installed ({exc}); it comes with the 'scale' "
            f"extra: {SCALE_HINT}"
        ) from None
    return ray, tune


def trial(config: dict[str, Any]) -> None:
    """The function of one trial: the run's ``train`` process, then its summary reported.

    Raises:
        RunError: the process failed (Ray retries the trial up to ``max_failures``).
    """
    from ray import tune

    run: dict[str, Any] = config["run"]
    log = Path(run["log"])
    log.parent.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", "sumo_rl_drive.cli", *run["args"]]
    with log.open("a") as handle:
        handle.write(log_header(run["study"], command))
        handle.flush()
        returncode = subprocess.run(
            command,
            stdin=subprocess.DEVNULL,
            stdout=handle,
            stderr=subprocess.STDOUT,
            cwd=run["cwd"],
            env=process_env(run["threads"]),
            preexec_fn=die_with_parent(),  # the process ends with its trial
            check=False,
        ).returncode
    if returncode != 0:
        raise RunError(f"{run['label']} exited with {returncode} (log {log}): {last_line(log)}")
    result = json.loads(Path(run["result"]).read_text())
    final = result["final"]
    tune.report(
        {
            "env_steps": final["env_steps"],
            "reward_per_step": final["reward_per_step"],
            "termination_rate": final["termination_rate"],
            "success_rate": final["success_rate"],
            "train_wall_s": result["wall_s"],
        }
    )


def _trial_config(spec: StudySpec, run: StudyRun, out: Path) -> dict[str, Any]:
    return {
        "study": spec.name,
        "label": run.label,
        "args": run.args(),
        "log": str(run.log),
        "result": str(RunPaths(run.folder).result),
        "cwd": str(out),
        "threads": spec.resources.cpus,
    }


def run_ray(
    spec: StudySpec,
    out: str | Path = "runs",
    address: str | None = None,
    *,
    workers: int | None = None,
    max_failures: int = 1,
    on_event: EventSink | None = None,
) -> StudyReport:
    """Train the study's unfinished runs as Ray Tune trials.

    Args:
        spec: the study.
        out: the folder of the run folders (on a cluster: shared by every node).
        address: a running cluster (``ray.init(address=...)``, e.g. ``auto`` or
            ``ray://head:10001``); none: a local Ray of ``workers × cpus`` CPUs (default: this
            machine's cores).
        workers: runs at once (local: sets Ray's CPUs; on a cluster: at most that many trials).
        max_failures: times a failed trial is started again.
        on_event: receives a line per trial event and the counts.

    Raises:
        RayExtraMissingError: Ray is not installed (the ``scale`` extra).
        StudyError: a run needs more CPUs than the local Ray has.
    """
    ray, tune = _import_ray()
    if workers is not None and workers < 1:
        raise StudyError(f"--workers must be at least 1, got {workers}")
    if max_failures < 0:
        raise StudyError(f"--max-failures must be 0 or more, got {max_failures}")
    root = Path(out).absolute()
    note: EventSink = on_event or (lambda _line, _counts: None)
    runs = spec.all_runs(root)
    outcomes = {r.label: skipped(r) for r in runs if r.finished()}
    pending = [r for r in runs if r.label not in outcomes]
    by_label = {r.label: r for r in pending}
    state = {"running": 0, "failed": 0, "done": len(outcomes)}
    attempts: dict[str, int] = {}

    def counts() -> Counts:
        return Counts(len(runs), state["done"], state["running"], state["failed"])

    if outcomes:
        note(f"{len(outcomes)} of {len(runs)} runs already finished, skipped", counts())
    if not pending:
        return StudyReport(spec.name, tuple(outcomes[r.label] for r in runs))
    cpus = spec.resources.cpus
    if address is None:
        num_cpus = workers * cpus if workers else (os.cpu_count() or 1)
        if cpus > num_cpus:
            raise StudyError(f"a run asks for {cpus} CPUs, the local Ray has {num_cpus}")
    root.mkdir(parents=True, exist_ok=True)

    def event(kind: str, run: dict[str, Any]) -> None:
        label = run["label"]
        if kind == "start":
            attempts[label] = attempts.get(label, 0) + 1
            state["running"] += 1
            note(f"started {label} (log {run['log']})", counts())
            return
        state["running"] -= 1
        if kind == "recover":
            note(f"retrying {label} after a failure (log {run['log']})", counts())
        elif kind == "complete":
            state["done"] += 1
            note(f"finished {label}", counts())
        else:
            state["failed"] += 1
            note(f"FAILED {label} (log {run['log']}): {last_line(Path(run['log']))}", counts())

    callback: Any = tune.Callback

    class Events(callback):
        """Forwards trial events to ``event`` (in this process; dropped when Tune pickles it)."""

        def __init__(self, sink: Callable[[str, dict[str, Any]], None]) -> None:
            self.sink: Callable[[str, dict[str, Any]], None] | None = sink

        def __getstate__(self) -> dict[str, Any]:
            return {"sink": None}

        def _send(self, kind: str, trial: Any) -> None:
            if self.sink is not None:
                self.sink(kind, trial.config["run"])

        def on_trial_start(self, iteration: int, trials: list[Any], trial: Any, **kw: Any) -> None:
            self._send("start", trial)

        def on_trial_recover(
            self, iteration: int, trials: list[Any], trial: Any, **kw: Any
        ) -> None:
            self._send("recover", trial)

        def on_trial_complete(
            self, iteration: int, trials: list[Any], trial: Any, **kw: Any
        ) -> None:
            self._send("complete", trial)

        def on_trial_error(self, iteration: int, trials: list[Any], trial: Any, **kw: Any) -> None:
            self._send("error", trial)

    started_here = not ray.is_initialized()
    if started_here:
        if address is None:
            ray.init(num_cpus=num_cpus, include_dashboard=False, log_to_driver=False)
        else:
            ray.init(address=address, log_to_driver=False)
    stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S")
    try:
        tuner = tune.Tuner(
            tune.with_resources(trial, {"cpu": cpus, "gpu": spec.resources.gpus}),
            param_space={"run": tune.grid_search([_trial_config(spec, r, root) for r in pending])},
            tune_config=tune.TuneConfig(
                max_concurrent_trials=workers if address is not None else None,
                trial_name_creator=_trial_name,
                trial_dirname_creator=_trial_name,
            ),
            run_config=tune.RunConfig(
                name=f"{spec.name}-{stamp}",
                storage_path=str((study_dir(spec, root) / "ray").absolute()),
                failure_config=tune.FailureConfig(max_failures=max_failures),
                verbose=0,
                callbacks=[Events(event)],
            ),
        )
        grid = tuner.fit()
    finally:
        if started_here:
            ray.shutdown()
    for result in grid:
        label = result.config["run"]["label"]
        wall = float((result.metrics or {}).get("time_total_s", 0.0))
        code = None if result.error is not None else 0  # a failure's status is in its log
        outcomes[label] = outcome_of(by_label[label], code, wall, attempts.get(label, 1))
    for label, run in by_label.items():  # a trial Ray never ran
        outcomes.setdefault(label, outcome_of(run, None, 0.0, 0))
    return StudyReport(spec.name, tuple(_in_order(outcomes, runs)))


def _trial_name(trial: Any) -> str:
    return str(trial.config["run"]["label"]).replace("/", "_")


def _in_order(outcomes: dict[str, RunOutcome], runs: tuple[StudyRun, ...]) -> list[RunOutcome]:
    return [outcomes[r.label] for r in runs]


__all__ = ["SCALE_HINT", "run_ray", "trial"]
