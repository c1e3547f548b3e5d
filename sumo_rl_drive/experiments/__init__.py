"""The experiment layer (thesis chapter 4): hyperparameter files, one run, evaluation, studies,
reports and recordings.

- :mod:`~sumo_rl_drive.experiments.hyperparams`: ``train/<task>/<algo>.yaml``, validated;
  :func:`make_model` builds any of the 88 (task, algorithm) pairs;
- :mod:`~sumo_rl_drive.experiments.evaluation`: a policy on fixed-seed episodes (thesis 4.1);
- :mod:`~sumo_rl_drive.experiments.run`: one run (:func:`train_run`), its folder
  (:mod:`~sumo_rl_drive.experiments.runfiles`), checkpoints and resume;
- :mod:`~sumo_rl_drive.experiments.record`: pictures and videos of an episode.

Nothing here starts SUMO or reads a file at import.
"""

from sumo_rl_drive.experiments.evaluation import (
    EVAL_SEEDS,
    EvalResult,
    eval_seeds,
    evaluate_baseline,
    evaluate_model,
    run_episodes,
)
from sumo_rl_drive.experiments.hyperparams import (
    load_hyperparameters,
    make_model,
    resolve_hyperparameters,
)
from sumo_rl_drive.experiments.run import RunError, RunResult, RunSpec, train_run

__all__ = [
    "EVAL_SEEDS",
    "EvalResult",
    "RunError",
    "RunResult",
    "RunSpec",
    "eval_seeds",
    "evaluate_baseline",
    "evaluate_model",
    "load_hyperparameters",
    "make_model",
    "resolve_hyperparameters",
    "run_episodes",
    "train_run",
]
