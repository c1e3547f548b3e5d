"""A report over run folders (thesis 4.1): ``sumo-rl-drive report RUNS_DIR``.

:func:`write_report` reads every run under ``RUNS_DIR`` (:func:`~sumo_rl_drive.experiments.
runset.discover_runs`) and writes, per task, the figures of :mod:`~sumo_rl_drive.experiments.
figures` and the tables below into ``report.md`` (default folder ``RUNS_DIR/report/``):

- final performance per algorithm: the last evaluation of every seed (its metric, termination
  rate and, for navigation tasks, success rate) aggregated as the interquartile mean with a 95 %
  stratified-bootstrap confidence interval over seeds, the number of seeds (partial ones named)
  and the steps reached; the baseline controller on the same evaluation seeds;
- the probability of improvement of each algorithm over each other one of the task, on the
  final metric;
- every run: status, steps reached, final values, training episodes, training time.

Bootstraps use :data:`~sumo_rl_drive.experiments.aggregate.BOOTSTRAP_SEED`, so the same runs give
the same report.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

from sumo_rl_drive.experiments.aggregate import (
    BOOTSTRAP_SEED,
    CONFIDENCE,
    DEFAULT_REPS,
    Estimate,
    interval_estimate,
    probability_of_improvement,
)
from sumo_rl_drive.experiments.figures import Figure, task_figures
from sumo_rl_drive.experiments.runset import (
    METRICS,
    Baseline,
    Metric,
    ReportError,
    Run,
    RunSet,
    discover_runs,
)

REPORT_FOLDER = "report"
"""The report's folder inside RUNS_DIR when no other is given."""


@dataclass(frozen=True)
class AlgoSummary:
    """The final performance of one algorithm on one task (IQM over its evaluated seeds)."""

    algo: str
    seeds: tuple[int, ...]
    """Seeds with at least one evaluation (the ones aggregated)."""
    partial: tuple[int, ...]
    """Seeds among them whose run has no ``result.json``."""
    unevaluated: tuple[int, ...]
    """Seeds of runs that have no evaluation yet (not aggregated)."""
    steps: tuple[int, int] | None
    """Fewest and most environment steps of the last evaluations (none: no seed evaluated)
    [steps]."""
    final: dict[str, Estimate] = field(default_factory=dict)
    """By ``evaluations.csv`` column: IQM and 95 % CI over seeds of the last evaluation."""


@dataclass(frozen=True)
class Improvement:
    """P(X > Y) on the final metric, with its 95 % CI."""

    x: str
    y: str
    estimate: Estimate
    runs_y: int


@dataclass(frozen=True)
class TaskSummary:
    """The tables of one task."""

    task: str
    navigation: bool
    algos: tuple[AlgoSummary, ...]
    improvements: tuple[Improvement, ...]
    baseline: Baseline | None
    baseline_note: str
    figures: tuple[Figure, ...]


@dataclass(frozen=True)
class Report:
    """What :func:`write_report` wrote."""

    markdown: Path
    figures: tuple[Path, ...]
    runs: RunSet
    tasks: tuple[TaskSummary, ...]


def _columns(metric: Metric, navigation: bool) -> list[str]:
    return [metric.key, "termination_rate"] + (["success_rate"] if navigation else [])


def summarize_algo(
    algo: str, runs: Sequence[Run], columns: Sequence[str], *, reps: int = DEFAULT_REPS
) -> AlgoSummary:
    """The final-performance row of one algorithm: each column's last evaluation per seed."""
    evaluated = [run for run in runs if len(run.evaluations)]
    final = {
        column: interval_estimate(
            [run.evaluations.column(column)[-1] for run in evaluated], "iqm", reps=reps
        )
        for column in columns
        if evaluated
    }
    reached = [run.steps_reached for run in evaluated]
    return AlgoSummary(
        algo,
        tuple(run.seed for run in evaluated),
        tuple(run.seed for run in evaluated if not run.finished),
        tuple(run.seed for run in runs if not len(run.evaluations)),
        (min(reached), max(reached)) if reached else None,
        final,
    )


def _baseline(runs: Sequence[Run]) -> tuple[Baseline | None, str]:
    """The baseline of a task's runs; the one over the most episodes where they differ."""
    found = [run.baseline for run in runs if run.baseline is not None]
    if not found:
        return None, "no finished run evaluated the baseline controller"
    distinct = sorted(set(found), key=lambda b: (-b.episodes, -found.count(b)))
    note = ""
    if len(distinct) > 1:
        note = (
            f"the runs hold {len(distinct)} different baseline evaluations (different "
            f"evaluation seeds); shown: the one over {distinct[0].episodes} episodes"
        )
    return distinct[0], note


def summarize_task(
    task: str, runs: dict[str, list[Run]], metric: Metric, *, reps: int = DEFAULT_REPS
) -> tuple[list[AlgoSummary], list[Improvement]]:
    """The final-performance rows and the probabilities of improvement of one task."""
    navigation = "Navigation" in task
    rows = [
        summarize_algo(a, rs, _columns(metric, navigation), reps=reps) for a, rs in runs.items()
    ]
    finals = {
        a: [run.evaluations.column(metric.key)[-1] for run in rs if len(run.evaluations)]
        for a, rs in runs.items()
    }
    algos = [a for a in runs if finals[a]]
    improvements = []
    for i, first in enumerate(algos):
        for second in algos[i + 1 :]:
            x, y = first, second
            estimate = probability_of_improvement(finals[x], finals[y], reps=reps)
            if estimate.point < 0.5:  # each pair once, the likelier winner first
                x, y = second, first
                estimate = probability_of_improvement(finals[x], finals[y], reps=reps)
            improvements.append(Improvement(x, y, estimate, len(finals[y])))
    return rows, improvements


def _steps(steps: tuple[int, int] | None) -> str:
    if steps is None:
        return "–"
    low, high = steps
    return f"{low:,}" if low == high else f"{low:,}–{high:,}"


def _value(value: float, column: str, metric: Metric) -> str:
    return f"{value:.0%}" if column.endswith("_rate") else f"{value:{metric.spec}}"


def _estimate(estimate: Estimate | None, column: str, metric: Metric) -> str:
    if estimate is None:
        return "–"
    point, low, high = (
        _value(v, column, metric) for v in (estimate.point, estimate.low, estimate.high)
    )
    return f"{point} [{low}, {high}]"


def _seeds(row: AlgoSummary) -> str:
    text = str(len(row.seeds))
    extra = []
    if row.partial:
        extra.append(f"partial: seed {', '.join(map(str, row.partial))}")
    if row.unevaluated:
        extra.append(f"not evaluated yet: seed {', '.join(map(str, row.unevaluated))}")
    return text + (f" ({'; '.join(extra)})" if extra else "")


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    return lines + ["| " + " | ".join(row) + " |" for row in rows]


_NAMES = {"termination_rate": "termination rate", "success_rate": "success rate"}


def task_markdown(
    summary: TaskSummary, runs: dict[str, list[Run]], metric: Metric, out: Path
) -> list[str]:
    """The section of one task in ``report.md`` (figures linked relative to ``out``)."""
    columns = _columns(metric, summary.navigation)
    names = [_NAMES.get(c, metric.label) for c in columns]
    lines = [f"## {summary.task}", "", "### Final performance", ""]
    lines.append(
        f"Last evaluation of every seed: interquartile mean [{CONFIDENCE:.0%} stratified-bootstrap "
        "confidence interval] over seeds."
    )
    lines.append("")
    rows = [
        [f"{row.algo}", _seeds(row), _steps(row.steps)]
        + [_estimate(row.final.get(c), c, metric) for c in columns]
        for row in summary.algos
    ]
    if summary.baseline is not None:
        b = summary.baseline
        rows.append(
            [f"baseline controller ({b.episodes} episode{'s' * (b.episodes != 1)})", "–", "–"]
            + [_value(b.value(c), c, metric) for c in columns]
        )
    ci = f"IQM [{CONFIDENCE:.0%} CI]"
    lines += _table(["algorithm", "seeds", "steps reached", *(f"{n}, {ci}" for n in names)], rows)
    if summary.baseline_note:
        lines += ["", f"Baseline: {summary.baseline_note}."]
    if summary.improvements:
        lines += ["", f"### Probability of improvement (final {metric.label})", ""]
        lines += _table(
            ["X", "Y", f"P(X > Y) [{CONFIDENCE:.0%} CI]", "seeds X / Y"],
            [
                [imp.x, imp.y, imp.estimate.format(".2f"), f"{imp.estimate.n} / {imp.runs_y}"]
                for imp in summary.improvements
            ],
        )
    lines += ["", "### Runs", ""]
    run_rows = []
    for algo, algo_runs in runs.items():
        for run in algo_runs:
            ev = run.evaluations
            last = [_value(ev.column(c)[-1], c, metric) if len(ev) else "–" for c in columns]
            wall = f"{run.wall_s:.0f}" if run.wall_s is not None else (
                f"{ev.wall_s[-1]:.0f} (last checkpoint)" if len(ev) else "–"
            )  # fmt: skip
            run_rows.append(
                [algo, str(run.seed), "finished" if run.finished else "partial",
                 f"{run.steps_reached:,} / {run.config.steps:,}", *last, str(len(run.episodes)),
                 wall]
            )  # fmt: skip
    lines += _table(
        ["algorithm", "seed", "status", "steps reached / planned", *(f"final {n}" for n in names),
         "training episodes", "training time [s]"],
        run_rows,
    )  # fmt: skip
    for figure in summary.figures:
        rel = os.path.relpath(figure.path, out)
        lines += [
            "",
            f"### {figure.title[0].upper()}{figure.title[1:]}",
            "",
            f"![{figure.title}]({rel})",
        ]
    return [*lines, ""]


def write_report(
    runs_dir: str | os.PathLike[str],
    out: str | os.PathLike[str] | None = None,
    metric: str = "reward_per_step",
    *,
    reps: int = DEFAULT_REPS,
    figures: bool = True,
) -> Report:
    """Read the runs under ``runs_dir`` and write ``report.md`` and its figures into ``out``.

    Args:
        runs_dir: the folder of the run folders (``sumo-rl-drive train --out``).
        out: the report's folder (none: ``runs_dir/report``); figures go to ``out/figures/``.
        metric: ``reward_per_step`` (evaluation reward per step; training episodes' return per
            step) or ``mean_return`` (the return).
        reps: bootstrap resamples per estimate.
        figures: also draw the figures (else the tables only).

    Raises:
        ReportError: bad run folders or files, or an unknown metric.
        PlotsExtraMissingError: rliable is not installed.
    """
    if metric not in METRICS:
        raise ReportError(f"unknown metric {metric!r}; known: {', '.join(METRICS)}")
    chosen = METRICS[metric]
    root = Path(runs_dir)
    target = Path(out) if out is not None else root / REPORT_FOLDER
    runset = discover_runs(root, skip=[target])
    if not any(len(run.evaluations) for run in runset.runs):
        raise ReportError(f"{root}: no run has an evaluation yet (evaluations.csv is empty)")
    algos = sorted({run.algo for run in runset.runs})

    def color(algo: str) -> str:
        return f"C{algos.index(algo) % 10}"

    summaries: list[TaskSummary] = []
    sections: list[str] = []
    for task in runset.tasks():
        runs = runset.of_task(task)
        baseline, note = _baseline([r for rs in runs.values() for r in rs])
        rows, improvements = summarize_task(task, runs, chosen, reps=reps)
        drawn = (
            task_figures(task, runs, chosen, baseline, target / "figures", color, reps=reps)
            if figures
            else []
        )
        summary = TaskSummary(
            task, "Navigation" in task, tuple(rows), tuple(improvements), baseline, note,
            tuple(drawn),
        )  # fmt: skip
        summaries.append(summary)
        sections += task_markdown(summary, runs, chosen, target)
    finished = sum(run.finished for run in runset.runs)
    head = [
        "# Training report",
        "",
        f"{len(runset.runs)} runs under `{root}` ({finished} finished, "
        f"{len(runset.runs) - finished} partial), {len(summaries)} task(s). Metric: "
        f"{chosen.label}. Curves: mean over seeds with a {CONFIDENCE:.0%} bootstrap band; "
        f"tables: interquartile mean with {CONFIDENCE:.0%} stratified-bootstrap confidence "
        f"intervals; {reps} resamples, bootstrap seed {BOOTSTRAP_SEED}.",
        "",
    ]
    if runset.notes:
        head += ["Not read (not part of the run layout):", ""]
        head += [f"- `{note}`" for note in runset.notes] + [""]
    target.mkdir(parents=True, exist_ok=True)
    markdown = target / "report.md"
    markdown.write_text("\n".join(head + sections))
    paths = tuple(f.path for s in summaries for f in s.figures)
    return Report(markdown, paths, runset, tuple(summaries))


__all__ = [
    "REPORT_FOLDER",
    "AlgoSummary",
    "Improvement",
    "Report",
    "ReportError",
    "TaskSummary",
    "summarize_algo",
    "summarize_task",
    "task_markdown",
    "write_report",
]
