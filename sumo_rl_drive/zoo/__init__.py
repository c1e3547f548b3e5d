"""rl-zoo3 as a client: its own train, enjoy and optimize on our tasks, algorithms and files.

rl-zoo3 (the ``zoo`` extra) knows SB3's and sb3-contrib's algorithms by a plain dict,
``rl_zoo3.ALGOS``. :func:`register` adds ours that it lacks (:data:`ZOO_ADDITIONS`: Double DQN
and IQN) with their Optuna samplers, then :func:`main` runs rl-zoo3's own ``train`` or
``enjoy`` with the arguments as given::

    sumo-rl-drive zoo train --algo iqn --env CruiseControl-v0
    sumo-rl-drive zoo optimize --algo sac --env LaneKeeping-v0 --n-trials 8 -n 6000
    sumo-rl-drive zoo enjoy --algo iqn --env CruiseControl-v0 -f logs --no-render
    python -m sumo_rl_drive.zoo train ...   # the same without the console script

Changes to the arguments, all of which can be overridden by giving the argument: a task id
without namespace (``CruiseControl-v0``) becomes the registered id
(``sumo_rl_drive/CruiseControl-v0``); ``train`` and ``optimize`` read the project's rl-zoo3
files ``train/zoo/<algo>.yml`` (generated with ``train/<task>/<algo>.yaml`` from
``train/generate.py``) unless ``--conf-file`` is given; ``optimize`` is ``train
--optimize-hyperparameters``. The tasks are registered with Gymnasium on import of
``sumo_rl_drive``, so ``--gym-packages`` is not needed (and harmless).

Hyperparameter search keeps what the sampler does not sample: rl-zoo3's samplers return a whole
``policy_kwargs`` (``net_arch``), which would drop a pixel task's features extractor; here the
sampled keys are merged into the file's ``policy_kwargs`` (:class:`ExperimentManager`).
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from sumo_rl_drive.zoo.args import COMMANDS, ZooArgumentError, zoo_argv
from sumo_rl_drive.zoo.logs import export_run, export_runs

CPU_SEARCH_FLAG = "--cpu-search"
"""Argument of ours (taken out before rl-zoo3 sees the rest): optimize on the CPU-sized
search space (:func:`register` ``cpu_search``)."""

ZOO_ADDITIONS: tuple[str, ...] = ("double_dqn", "iqn")
"""Algorithms of ours (:data:`sumo_rl_drive.algos.ALGORITHMS`) that rl-zoo3 lacks."""


def register(cpu_search: bool = False) -> None:
    """Add our algorithms, their samplers and :class:`ExperimentManager` to rl-zoo3 (idempotent).

    With ``cpu_search``, every off-policy algorithm's sampler searches the CPU-sized space of
    :func:`~sumo_rl_drive.zoo.samplers.cpu_sized` (batches of 16-256, nets of 2 x 64 or
    2 x 256) for the rest of the process.

    After this, ``rl_zoo3.ALGOS`` holds all eight algorithms of :data:`ALGORITHMS
    <sumo_rl_drive.algos.ALGORITHMS>` under their keys (the six rl-zoo3 has are the same
    classes), and rl-zoo3's ``train()`` builds its experiments with our
    :class:`ExperimentManager`.
    """
    import rl_zoo3.hyperparams_opt as opt
    import rl_zoo3.train
    import rl_zoo3.utils

    from sumo_rl_drive.algos import ALGORITHMS
    from sumo_rl_drive.zoo.manager import ExperimentManager
    from sumo_rl_drive.zoo.samplers import CONVERTERS, SAMPLERS, ZOO_SAMPLERS, cpu_sized

    # rl_zoo3's tables are typed after their first entries; ours take any sampler/converter
    converters: dict[str, Any] = opt.HYPERPARAMS_CONVERTER
    samplers: dict[str, Any] = opt.HYPERPARAMS_SAMPLER
    for key in ZOO_ADDITIONS:
        rl_zoo3.utils.ALGOS[key] = ALGORITHMS[key]
        converters[key] = CONVERTERS[key]
    for key in ALGORITHMS:
        sampler = SAMPLERS[key] if key in SAMPLERS else ZOO_SAMPLERS[key]
        samplers[key] = cpu_sized(sampler) if cpu_search else sampler
    rl_zoo3.train.ExperimentManager = ExperimentManager  # type: ignore[misc]


def zoo_conf_path(algo: str) -> Path:
    """The project's rl-zoo3 hyperparameter file of ``algo``: ``train/zoo/<algo>.yml``."""
    from sumo_rl_drive.experiments.hyperparams import train_dir

    return train_dir() / "zoo" / f"{algo}.yml"


def run(command: str, args: Sequence[str]) -> None:
    """Run rl-zoo3's ``train`` (``command`` ``train`` or ``optimize``) or ``enjoy`` with
    ``args`` (after :func:`zoo_argv`), our algorithms registered first (``--cpu-search`` among
    ``args``: on the CPU-sized search space).

    Raises:
        ZooArgumentError: an unknown command.
    """
    args = list(args)
    cpu_search = CPU_SEARCH_FLAG in args
    argv = zoo_argv(command, [a for a in args if a != CPU_SEARCH_FLAG], zoo_conf_path)
    register(cpu_search)
    if command == "enjoy":
        from rl_zoo3.enjoy import enjoy as entry
    else:
        from rl_zoo3.train import train as entry
    saved = sys.argv
    sys.argv = [f"rl_zoo3.{'enjoy' if command == 'enjoy' else 'train'}", *argv]
    try:
        entry()
    finally:
        sys.argv = saved


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m sumo_rl_drive.zoo COMMAND ARGS...`` (``sumo-rl-drive zoo`` is the same)."""
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] not in COMMANDS:
        print(f"usage: python -m sumo_rl_drive.zoo {{{','.join(COMMANDS)}}} [rl-zoo3 arguments]")
        return 2
    run(args[0], args[1:])
    return 0


__all__ = [
    "COMMANDS",
    "CPU_SEARCH_FLAG",
    "ZOO_ADDITIONS",
    "ZooArgumentError",
    "export_run",
    "export_runs",
    "main",
    "register",
    "run",
    "zoo_argv",
    "zoo_conf_path",
]
