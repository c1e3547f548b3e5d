"""The figures of a report: learning and training curves of one task (thesis 4.1, figs. 4.1-4.11).

Each figure has one line per algorithm (the mean over its seeds) with a 95 % bootstrap band
across seeds, and the task's baseline controller as a dashed horizontal line:

- learning curves: the evaluation metric of each checkpoint against environment steps, and
  against training wall-clock time (evaluations excluded);
- the training curve: the metric of the training episodes, each run a piecewise-constant
  function of environment steps (the value of its last finished episode), read on a common grid;
- the evaluation termination rate and, for navigation tasks, the success rate, against steps.

Matplotlib is imported inside the functions, with the Agg backend (files only, no display).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from sumo_rl_drive.experiments.aggregate import (
    CONFIDENCE,
    DEFAULT_REPS,
    CurveBand,
    curve_band,
    piecewise_constant,
    step_grid,
    training_curve,
)
from sumo_rl_drive.experiments.runset import Baseline, Metric, Run

TRAINING_GRID_POINTS = 400
"""Points of the common step grid that training curves are read at."""


@dataclass(frozen=True)
class Figure:
    """A figure file of a report."""

    kind: str
    """``learning_steps``, ``learning_wall``, ``training_steps``, ``termination`` or ``success``."""
    title: str
    path: Path


@dataclass(frozen=True, eq=False)
class Series:
    """One algorithm's line in a figure."""

    label: str
    band: CurveBand
    color: Any
    marks: NDArray[np.bool_] | None = None
    """Points to mark (the checkpoints); none: every point, where the figure marks points."""


def _union(arrays: Sequence[NDArray[np.float64]]) -> NDArray[np.float64]:
    parts = [a for a in arrays if a.size]
    return np.unique(np.concatenate(parts)) if parts else np.zeros(0)


def _with_ends(grid: NDArray[np.float64], ends: Sequence[float]) -> NDArray[np.float64]:
    """``grid`` and, for each run end inside it, the point just after it: a piecewise-constant
    (``steps-post``) drawing then changes the runs it averages exactly where one ends."""
    if not grid.size:
        return grid
    after = np.nextafter(np.asarray(ends, dtype=np.float64), np.inf)
    return np.unique(np.concatenate([grid, after[after < grid[-1]]]))


def evaluation_curve(
    runs: Sequence[Run],
    column: str,
    x: str = "env_steps",
    *,
    reps: int = DEFAULT_REPS,
    hold_finished: bool = False,
) -> CurveBand:
    """The mean over runs of an ``evaluations.csv`` column against ``env_steps`` or ``wall_s``.

    The grid is the union of the runs' checkpoints; a run holds its last evaluation between its
    own checkpoints (piecewise constant) and has no value after its last one. With
    ``hold_finished`` (the curve against training time) a finished run keeps its final value up
    to the end of the slowest run: its final policy is there from then on; a partial run still
    ends at its last checkpoint (and the grid gets the point just after it, so that a
    ``steps-post`` drawing changes its runs exactly there).
    """
    lasts = [float(run.evaluations.column(x)[-1]) for run in runs]
    grid = _union([run.evaluations.column(x) for run in runs])
    ends = list(lasts)
    if hold_finished:
        ends = [max(lasts) if run.finished else last for run, last in zip(runs, lasts, strict=True)]
        grid = _with_ends(grid, [e for run, e in zip(runs, ends, strict=True) if not run.finished])
    rows = [
        piecewise_constant(run.evaluations.column(x), run.evaluations.column(column), grid, end)
        for run, end in zip(runs, ends, strict=True)
    ]
    return curve_band(grid, np.array(rows).reshape(len(runs), grid.size), "mean", reps=reps)


def training_band(
    runs: Sequence[Run], metric: Metric, end: float, *, reps: int = DEFAULT_REPS
) -> CurveBand:
    """The thesis's training curve of ``runs`` on a grid of 0..``end`` environment steps."""
    per_run = [(run.episodes.env_steps, run.episodes.values(metric), run.last_step) for run in runs]
    grid = _with_ends(step_grid(end, TRAINING_GRID_POINTS), [run.last_step for run in runs])
    return training_curve(per_run, grid, "mean", reps=reps)


def _time_unit(seconds: float) -> tuple[float, str]:
    if seconds > 2 * 3600:
        return 3600.0, "h"
    if seconds > 120:
        return 60.0, "min"
    return 1.0, "s"


def plot_curves(
    path: Path,
    series: Sequence[Series],
    *,
    title: str,
    xlabel: str,
    ylabel: str,
    baseline: float | None,
    x_scale: float = 1.0,
    steps: bool = True,
    rate: bool = False,
    markers: bool = False,
) -> Path:
    """Write one figure: each series' center line with its band, and the baseline line.

    Args:
        path: the PNG to write.
        series: the algorithms.
        x_scale: x values are divided by it (seconds to minutes, ...).
        steps: draw piecewise-constant (``steps-post``) lines; else straight segments.
        rate: the y axis is a rate in [0, 1], shown in percent.
        markers: mark the points (checkpoints).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import EngFormatter, MaxNLocator, PercentFormatter

    fig, ax = plt.subplots(figsize=(9.0, 4.2), dpi=110)
    try:
        drawstyle = "steps-post" if steps else "default"
        for s in series:
            x = s.band.x / x_scale
            ok = np.isfinite(s.band.center)
            ax.plot(x, s.band.center, drawstyle=drawstyle, color=s.color, label=s.label, lw=1.6)
            if markers:
                marks = ok if s.marks is None else ok & s.marks
                ax.plot(x[marks], s.band.center[marks], "o", color=s.color, markersize=3)
            ax.fill_between(
                x, s.band.low, s.band.high, where=ok, step="post" if steps else None,
                color=s.color, alpha=0.2, lw=0, interpolate=not steps,
            )  # fmt: skip
        if baseline is not None:
            ax.axhline(baseline, color="black", ls="--", lw=1.2, label="baseline controller")
        ax.set_title(title, fontsize=11)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if x_scale == 1.0 and "steps" in xlabel:
            ax.xaxis.set_major_locator(MaxNLocator(integer=True))
            ax.xaxis.set_major_formatter(EngFormatter(sep=""))
        if rate:
            ax.yaxis.set_major_formatter(PercentFormatter(1.0))
            ax.set_ylim(-0.04, 1.04)
        ends = [np.nanmax(s.band.x[np.isfinite(s.band.center)], initial=0.0) for s in series]
        right = max(ends, default=0.0) / x_scale
        ax.set_xlim(0, right * 1.03 if right > 0 else 1.0)  # one checkpoint at 0: a unit axis
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
        fig.tight_layout()  # room for the tick labels and the legend at the right
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path)
    finally:
        plt.close(fig)
    return path


def _checkpoint_series(
    label: str, runs: Sequence[Run], column: str, color: Any, reps: int
) -> Series:
    """A column against training time, its checkpoints marked."""
    band = evaluation_curve(runs, column, "wall_s", reps=reps, hold_finished=True)
    marks = np.isin(band.x, _union([run.evaluations.wall_s for run in runs]))
    return Series(label, band, color, marks)


def _label(algo: str, runs: Sequence[Run]) -> str:
    partial = sum(not run.finished for run in runs)
    seeds = f"{len(runs)} seed{'s' if len(runs) != 1 else ''}"
    return f"{algo} ({seeds}{f', {partial} partial' if partial else ''})"


def task_figures(
    task: str,
    runs: Mapping[str, Sequence[Run]],
    metric: Metric,
    baseline: Baseline | None,
    out: Path,
    color: Callable[[str], Any],
    *,
    reps: int = DEFAULT_REPS,
) -> list[Figure]:
    """The figures of one task, written to ``out/<task>_<kind>.png``.

    Args:
        runs: the task's runs by algorithm; runs without an evaluation are left out of the
            learning curves, runs without a training episode out of the training curve.
        color: the color of an algorithm (the same in every figure of a report).
    """
    evaluated = {a: [r for r in rs if len(r.evaluations)] for a, rs in runs.items()}
    evaluated = {a: rs for a, rs in evaluated.items() if rs}
    trained = {a: [r for r in rs if len(r.episodes)] for a, rs in runs.items()}
    trained = {a: rs for a, rs in trained.items() if rs}
    figures: list[Figure] = []
    band = f"mean and {CONFIDENCE:.0%} bootstrap CI over seeds"

    def add(kind: str, title: str, series: list[Series], **kwargs: Any) -> None:
        if not series:
            return
        path = out / f"{task}_{kind}.png"
        plot_curves(path, series, title=f"{task}: {title}\n({band})", **kwargs)
        figures.append(Figure(kind, title, path))

    def base(key: str) -> float | None:
        return None if baseline is None else baseline.value(key)

    by_steps = {a: evaluation_curve(rs, metric.key, reps=reps) for a, rs in evaluated.items()}
    add(
        "learning_steps", f"evaluation {metric.label} (learning curve)",
        [Series(_label(a, rs), by_steps[a], color(a)) for a, rs in evaluated.items()],
        xlabel="environment steps", ylabel=metric.label, baseline=base(metric.key),
        steps=False, markers=True,
    )  # fmt: skip
    walls = [float(r.evaluations.wall_s[-1]) for rs in evaluated.values() for r in rs]
    scale, unit = _time_unit(max(walls, default=0.0))
    add(
        "learning_wall", f"evaluation {metric.label} against training time",
        [
            _checkpoint_series(_label(a, rs), rs, metric.key, color(a), reps)
            for a, rs in evaluated.items()
        ],
        xlabel=f"training wall-clock time [{unit}] (evaluations excluded)",
        ylabel=metric.label, baseline=base(metric.key), x_scale=scale, markers=True,
    )  # fmt: skip
    end = max((r.last_step for rs in trained.values() for r in rs), default=0.0)
    what = "return per step" if metric.per_step else "return"
    add(
        "training_steps", f"training episodes' {what} (training curve)",
        [
            Series(_label(a, rs), training_band(rs, metric, end, reps=reps), color(a))
            for a, rs in trained.items()
        ],
        xlabel="environment steps", ylabel=f"{what} (last finished episode)",
        baseline=base(metric.key),
    )  # fmt: skip
    rates = [("termination", "termination_rate", "evaluation termination rate")]
    if "Navigation" in task:
        rates.append(("success", "success_rate", "evaluation success rate"))
    for kind, column, title in rates:
        add(
            kind, title,
            [
                Series(_label(a, rs), evaluation_curve(rs, column, reps=reps), color(a))
                for a, rs in evaluated.items()
            ],
            xlabel="environment steps", ylabel=title.removeprefix("evaluation "),
            baseline=base(column), steps=False, rate=True, markers=True,
        )  # fmt: skip
    return figures


__all__ = [
    "TRAINING_GRID_POINTS",
    "Figure",
    "Series",
    "evaluation_curve",
    "plot_curves",
    "task_figures",
    "training_band",
]
