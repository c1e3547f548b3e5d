"""Distilling a teacher into a pixel student by DAgger ("Learning by Cheating", issue 21).

``sumo-rl-drive train --task <pixel task> --algo A --teacher <run folder | baseline>``:
:func:`distill_run` trains the pixel architecture of algorithm ``A`` (its file
``train/<task>/<A>.yaml``) to imitate a teacher that sees privileged state, and writes an
ordinary run folder (:mod:`sumo_rl_drive.experiments.runfiles`), so the student loads,
evaluates, records and resumes like any run.

- The teacher (:func:`make_teacher`): ``"baseline"``, the task's classical controller, or the
  folder of a run trained on the pixel task itself or on its vector sibling
  (``LaneKeepingPixels-v0`` -> ``LaneKeeping-v0``), which then acts on the sibling's vector
  observation built from the pixel env's state.
- DAgger: iteration ``i`` drives ``labels`` steps; at each step the teacher's action is
  executed with probability ``beta[i]`` (the last value repeats; iteration 0 is the teacher's
  alone by default) and the student's otherwise, and every visited state is labelled with the
  teacher's action there. The rows are aggregated (at most ``dataset_cap``), the student is
  trained ``epochs`` passes over all of them, and evaluated on the run's fixed seeds: a row of
  ``evaluations.csv`` at ``env_steps`` = labels so far, and one of ``distill.csv``.
- The student: an actor-critic (sac, tqc, td3, ddpg) regresses its deterministic action on the
  teacher's (mean squared error; the actor's gradient reaches the shared features extractor
  here); a Q-learner (dqn, double_dqn, qrdqn, iqn) acts by relative control, so its label is
  the discrete action whose result is nearest the teacher's absolute controls, and its
  Q-values (mean over quantiles) are trained as the logits of a classifier (cross-entropy).
  Target networks get the trained weights after every iteration.
- Each iteration ends with a checkpoint (``checkpoints/model_<labels>.zip``, the data set
  ``checkpoints/dataset_<labels>.npz``, ``checkpoints/state.json``); a killed run resumes from
  the last one, a finished one is reported and skipped.
- ``finetune_steps`` > 0: the algorithm's own ``learn`` continues from the student, its replay
  buffer pre-filled with the collected transitions.

The parts: :mod:`~sumo_rl_drive.experiments.distill_spec` (:class:`DistillSpec`, the error, the
run folder's settings), :mod:`~sumo_rl_drive.experiments.teachers` (the teachers),
:mod:`~sumo_rl_drive.experiments.distill_fit` (collection, the student's training, the buffer's
pre-fill), :mod:`~sumo_rl_drive.experiments.distill_data` (the data set) and
:mod:`~sumo_rl_drive.experiments.distill_loop` (the loop); this module starts a run and names
them all.
"""

from __future__ import annotations

import json
import os
from collections.abc import Callable

import yaml

from sumo_rl_drive.experiments.checkpoint import CheckpointState
from sumo_rl_drive.experiments.distill_data import nearest_discrete
from sumo_rl_drive.experiments.distill_fit import collect, fit_student, prefill, sync_targets
from sumo_rl_drive.experiments.distill_loop import Distiller
from sumo_rl_drive.experiments.distill_spec import (
    BASELINE_TEACHER,
    DISTILL_FIELDS,
    DistillError,
    DistillSpec,
    check_pixel_task,
    check_same_run,
    distill_path,
    distill_settings,
    pixel_tasks,
    vector_sibling,
)
from sumo_rl_drive.experiments.hyperparams import hyperparameter_path
from sumo_rl_drive.experiments.provenance import versions
from sumo_rl_drive.experiments.run_spec import RunResult, RunSpec, existing_run
from sumo_rl_drive.experiments.runfiles import RunPaths, split_rows_after, write_json
from sumo_rl_drive.experiments.teachers import (
    BaselineTeacher,
    RunTeacher,
    Teacher,
    evaluate_teacher,
    make_teacher,
)


def distill_run(
    run: RunSpec,
    distill: DistillSpec,
    out: str | os.PathLike[str] = "runs",
    *,
    resume: bool = False,
    log: Callable[[str], None] | None = None,
    teacher: Teacher | None = None,
    on_iteration: Callable[[int], None] | None = None,
) -> RunResult:
    """Distil ``distill.teacher`` into a ``run.algo`` pixel student; see the module docstring.

    ``run`` gives the task, algorithm, seed, evaluation episodes, hyperparameter overrides,
    device and threads; its ``steps`` is replaced by the labels plus the fine-tuning steps
    (``eval_every`` spaces the fine-tuning's checkpoints).

    Args:
        run: the run's settings.
        distill: the distillation's.
        out: the folder of all runs; this run's is ``<out>/<task>/<algo>/seed<seed>``.
        resume: continue the run in its folder from its last checkpoint (a finished run is
            returned as it is, with ``skipped=True``).
        log: where to write one line per iteration and the notes.
        teacher: a teacher object to use instead of the one ``distill.teacher`` names (its
            identity is recorded; tests).
        on_iteration: called with each iteration's number once its checkpoint is committed.

    Raises:
        DistillError: not a pixel task, a multi-agent or multi-env run, a bad teacher, a folder
            holding another run, a resume with other settings.
    """
    note = log or (lambda _msg: None)
    check_pixel_task(run.task)
    if run.agents is not None or run.n_envs != 1:
        raise DistillError("distillation trains one single-agent env (n_envs 1)")
    run = run.model_copy(update={"steps": distill.total_labels + distill.finetune_steps})
    config = run.hyperparameters()
    if config.normalize_observations:
        raise DistillError(
            f"{hyperparameter_path(run.task, run.algo, run.hyperparameter_root)}: "
            "normalize_observations is not supported by distillation"
        )
    if teacher is None:
        teacher = make_teacher(distill.teacher, run.task)
    paths = RunPaths(run.folder(out))
    existing = existing_run(paths, resume, note, DistillError)
    if isinstance(existing, RunResult):
        return existing
    settings = distill_settings(run, distill, config, teacher.identity())
    state: CheckpointState | None = None
    if existing:
        check_same_run(paths, settings)
        state = CheckpointState.read(paths)
    paths.root.mkdir(parents=True, exist_ok=True)
    files = (paths.episodes, paths.evaluations, paths.evaluation_episodes, distill_path(paths))
    if state is None:
        for path in files:
            split_rows_after(path, -1, paths.discarded)
        paths.config.write_text(yaml.safe_dump(settings, sort_keys=False))
    else:
        moved = sum(split_rows_after(path, state.env_steps, paths.discarded) for path in files)
        note(
            f"{paths.root}: resuming from the checkpoint at {state.env_steps:,} labels"
            + (f" ({moved} rows written after it moved to discarded/)" if moved else "")
        )
    entries = json.loads(paths.versions.read_text()) if paths.versions.exists() else []
    write_json(paths.versions, [*entries, versions()])
    if run.torch_threads is not None:
        import torch

        torch.set_num_threads(run.torch_threads)
    return Distiller(run, distill, config, paths, teacher, note, on_iteration).go(state)


__all__ = [
    "BASELINE_TEACHER",
    "DISTILL_FIELDS",
    "BaselineTeacher",
    "DistillError",
    "DistillSpec",
    "RunTeacher",
    "Teacher",
    "check_pixel_task",
    "collect",
    "distill_path",
    "distill_run",
    "evaluate_teacher",
    "fit_student",
    "make_teacher",
    "nearest_discrete",
    "pixel_tasks",
    "prefill",
    "sync_targets",
    "vector_sibling",
]
