"""Aggregate statistics over runs (thesis 4.1.3; Agarwal et al. 2021, rliable).

Pure functions over arrays; the run folders are read by :mod:`sumo_rl_drive.experiments.report`.

- point estimates over seeds: the interquartile mean (:func:`iqm`, the 25 % trimmed mean),
  :func:`mean`, :func:`median`;
- 95 % stratified-bootstrap confidence intervals (:func:`interval_estimate`) and the probability
  of improvement of one algorithm over another (:func:`probability_of_improvement`), both through
  ``rliable.library.get_interval_estimates`` with a fixed bootstrap seed, so that a report made
  twice from the same runs holds the same numbers;
- curves: one value per run and grid point (:func:`piecewise_constant`: the value of the last
  event at or before each point, e.g. the return per step of the last finished training episode),
  aggregated across runs with a bootstrap band (:func:`curve_band`, :func:`training_curve`).

rliable, scipy and arch come with the ``plots`` extra; they are imported when a function needs
them, and :class:`PlotsExtraMissingError` names the extra when they are absent.
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from sumo_rl_drive.errors import SumoRlDriveError

Statistic = Literal["iqm", "mean", "median"]
"""How runs are aggregated at one point: interquartile mean, mean or median."""

BOOTSTRAP_SEED = 0
"""Seed of every bootstrap, set afresh for each estimate, so that an estimate depends on its
data only, not on what was computed before it."""
CONFIDENCE = 0.95
"""Coverage of the confidence intervals."""
DEFAULT_REPS = 2000
"""Bootstrap resamples per estimate."""


class PlotsExtraMissingError(SumoRlDriveError, RuntimeError):
    """rliable (the ``plots`` extra) cannot be imported."""


def _rliable() -> tuple[Any, Any]:
    """``(rliable.library, rliable.metrics)``, or :class:`PlotsExtraMissingError`."""
    try:
        from rliable import library, metrics
    except ImportError as exc:
        raise PlotsExtraMissingError(
            "the report needs the 'plots' extra (rliable, pandas<3, arch, scipy): "
            f"pip install 'sumo-rl-drive[plots]' ({exc})"
        ) from None
    return library, metrics


def _scores(values: ArrayLike) -> NDArray[np.float64]:
    """Values as an rliable score matrix (runs x tasks); a 1-d array is one task."""
    array = np.asarray(values, dtype=np.float64)
    if array.ndim == 1:
        array = array[:, None]
    if array.ndim != 2 or array.shape[0] == 0:
        raise ValueError(f"expected scores of shape (runs,) or (runs, tasks), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError("scores must be finite numbers")
    return array


def _aggregator(statistic: Statistic) -> Callable[[NDArray[np.float64]], float]:
    _, metrics = _rliable()
    functions = {
        "iqm": metrics.aggregate_iqm,
        "mean": metrics.aggregate_mean,
        # rliable's aggregate_median is the median of the per-task means: over one task, the
        # mean; the median of the runs' scores is meant here
        "median": lambda scores: np.median(scores),
    }
    if statistic not in functions:
        raise ValueError(f"unknown statistic {statistic!r}; known: {', '.join(functions)}")
    return functions[statistic]


def iqm(values: ArrayLike) -> float:
    """Interquartile mean over all runs (and tasks): the mean of the middle 50 % of the scores
    (``scipy.stats.trim_mean`` with 25 % cut from each end; of ``[1, 2, 3, 4]``: 2.5)."""
    return float(_aggregator("iqm")(_scores(values)))


def mean(values: ArrayLike) -> float:
    """Mean over all runs (and tasks)."""
    return float(_aggregator("mean")(_scores(values)))


def median(values: ArrayLike) -> float:
    """Median over all runs (and tasks) of the scores (not rliable's ``aggregate_median``,
    which is the median of the per-task means)."""
    return float(_aggregator("median")(_scores(values)))


@dataclass(frozen=True)
class Estimate:
    """A point estimate with its confidence interval, in the unit of the scores."""

    point: float
    low: float
    high: float
    n: int
    """Number of runs it was computed from (of the first algorithm, for an improvement)."""

    def format(self, spec: str = ".3f") -> str:
        """``point [low, high]``, each formatted with ``spec``."""
        return f"{self.point:{spec}} [{self.low:{spec}}, {self.high:{spec}}]"


def _estimates(
    scores: dict[str, Any], func: Callable[..., Any], reps: int, confidence: float, seed: int
) -> tuple[dict[str, Any], dict[str, Any]]:
    library, _ = _rliable()
    # rliable 1.2's stratified bootstraps draw their resamples from NumPy's global generator
    # (``np.random.choice`` in ``update_indices``), whatever ``random_state`` says: seed it
    # here, and give the caller's global state back afterwards.
    saved = np.random.get_state()
    np.random.seed(seed)
    try:
        with warnings.catch_warnings():
            # rliable hands arch a RandomState through the deprecated ``random_state`` keyword
            warnings.filterwarnings("ignore", message="random_state is deprecated")
            return library.get_interval_estimates(
                scores,
                func,
                reps=reps,
                confidence_interval_size=confidence,
                random_state=np.random.RandomState(seed),
            )
    finally:
        np.random.set_state(saved)


def interval_estimate(
    values: ArrayLike,
    statistic: Statistic = "iqm",
    *,
    reps: int = DEFAULT_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> Estimate:
    """The aggregate of ``values`` over runs with its stratified-bootstrap confidence interval
    (percentile method; runs resampled with replacement within each task).

    Args:
        values: one score per run, shape (runs,), or (runs, tasks).
        statistic: the aggregate.
        reps: bootstrap resamples.
        confidence: coverage of the interval.
        seed: bootstrap seed.
    """
    scores = _scores(values)
    aggregate = _aggregator(statistic)
    points, intervals = _estimates(
        {"x": scores}, lambda s: np.array([aggregate(s)]), reps, confidence, seed
    )
    low, high = np.asarray(intervals["x"], dtype=np.float64).reshape(2)
    return Estimate(float(points["x"][0]), float(low), float(high), scores.shape[0])


def probability_of_improvement(
    x: ArrayLike,
    y: ArrayLike,
    *,
    reps: int = DEFAULT_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> Estimate:
    """P(X > Y): the probability that a run of algorithm X scores higher than a run of Y (ties
    count one half; the Mann-Whitney U statistic over ``len(x) * len(y)``, averaged over tasks),
    with a stratified-bootstrap interval that resamples the runs of X and of Y independently.

    Args:
        x: one score per run of X, shape (runs,) or (runs, tasks).
        y: one score per run of Y, with as many tasks as ``x``.
    """
    _, metrics = _rliable()
    sx, sy = _scores(x), _scores(y)
    if sx.shape[1] != sy.shape[1]:
        raise ValueError(f"x has {sx.shape[1]} tasks, y has {sy.shape[1]}")
    points, intervals = _estimates(
        {"xy": [sx, sy]}, metrics.probability_of_improvement, reps, confidence, seed
    )
    low, high = np.asarray(intervals["xy"], dtype=np.float64).reshape(2)
    return Estimate(float(points["xy"]), float(low), float(high), sx.shape[0])


def piecewise_constant(
    event_x: ArrayLike, values: ArrayLike, grid: ArrayLike, end: float | None = None
) -> NDArray[np.float64]:
    """A run's metric as a piecewise-constant function of ``x``, read at ``grid``.

    At each grid point the value is that of the last event at or before it (events ordered by
    ``event_x``, ties keep their order); before the first event, and after ``end`` (the last
    ``x`` the run reached; none: the last event), it is NaN: the run has no value there.

    >>> piecewise_constant([10, 20], [1.0, 3.0], [0, 10, 15, 20, 25], end=30).tolist()
    [nan, 1.0, 1.0, 3.0, 3.0]
    """
    xs = np.asarray(event_x, dtype=np.float64)
    vs = np.asarray(values, dtype=np.float64)
    at = np.asarray(grid, dtype=np.float64)
    if xs.shape != vs.shape or xs.ndim != 1:
        raise ValueError(f"event_x and values must be 1-d of one length: {xs.shape}, {vs.shape}")
    out = np.full(at.shape, np.nan)
    if xs.size == 0:
        return out
    order = np.argsort(xs, kind="stable")
    xs, vs = xs[order], vs[order]
    index = np.searchsorted(xs, at, side="right") - 1
    last = xs[-1] if end is None else max(float(end), xs[-1])
    inside = (index >= 0) & (at <= last)
    out[inside] = vs[index[inside]]
    return out


@dataclass(frozen=True, eq=False)
class CurveBand:
    """An aggregate curve across runs: ``center`` with its band ``[low, high]`` at each ``x``;
    NaN where no run has a value. ``runs`` counts the runs with a value at each point."""

    x: NDArray[np.float64]
    center: NDArray[np.float64]
    low: NDArray[np.float64]
    high: NDArray[np.float64]
    runs: NDArray[np.int64]


def curve_band(
    x: ArrayLike,
    matrix: ArrayLike,
    statistic: Statistic = "mean",
    *,
    reps: int = DEFAULT_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> CurveBand:
    """Aggregate per-run curves point by point, with a bootstrap band across runs.

    Args:
        x: the grid, shape (points,).
        matrix: one row per run, shape (runs, points); NaN where a run has no value. Each point
            is aggregated over the runs that have a value there, and bootstrapped on its own
            (rliable resamples the runs of every point apart); points whose runs hold the same
            values (a stretch of a piecewise-constant curve) share one estimate, so that a band
            is constant where the curves are.
        statistic: the aggregate at each point.
    """
    grid = np.asarray(x, dtype=np.float64)
    values = np.asarray(matrix, dtype=np.float64)
    if values.ndim != 2 or values.shape[1] != grid.shape[0]:
        raise ValueError(f"matrix must be (runs, {grid.shape[0]}), got {values.shape}")
    column = _column_aggregator(statistic)
    covered = np.isfinite(values)
    runs = covered.sum(axis=0).astype(np.int64)
    # one estimate per distinct column (no value: +inf, which no finite score equals)
    distinct, inverse = np.unique(np.where(covered, values, np.inf).T, axis=0, return_inverse=True)
    found = np.full((3, distinct.shape[0]), np.nan)  # center, low, high per distinct column
    has = np.isfinite(distinct)  # (distinct columns, runs)
    patterns: dict[bytes, list[int]] = {}
    for index in range(distinct.shape[0]):
        if has[index].any():
            patterns.setdefault(has[index].tobytes(), []).append(index)
    for indices in patterns.values():
        block = distinct[np.ix_(indices, has[indices[0]])].T[:, None, :]  # runs x 1 x columns
        estimates, intervals = _estimates({"c": block}, column, reps, confidence, seed)
        found[0, indices] = estimates["c"]
        found[1:, indices] = np.asarray(intervals["c"]).reshape(2, len(indices))
    center, low, high = found[:, np.asarray(inverse).reshape(-1)]
    return CurveBand(grid, center, low, high, runs)


def _column_aggregator(
    statistic: Statistic,
) -> Callable[[NDArray[np.float64]], NDArray[np.float64]]:
    """The aggregate over runs (and tasks) of each point of a (runs, tasks, points) array: the
    same numbers as rliable's ``aggregate_*`` applied point by point."""
    _rliable()
    from scipy.stats import trim_mean

    def flat(scores: NDArray[np.float64]) -> NDArray[np.float64]:
        return scores.reshape(-1, scores.shape[-1])

    if statistic == "iqm":
        return lambda s: np.asarray(trim_mean(flat(s), proportiontocut=0.25, axis=0))
    if statistic == "mean":
        return lambda s: np.asarray(flat(s).mean(axis=0))
    if statistic == "median":
        return lambda s: np.asarray(np.median(flat(s), axis=0))
    raise ValueError(f"unknown statistic {statistic!r}; known: iqm, mean, median")


def step_grid(end: float, points: int = 400) -> NDArray[np.float64]:
    """``points`` evenly spaced values from 0 to ``end`` (fewer, whole numbers, when ``end`` is
    small): the common grid that per-run curves are read at."""
    if end <= 0:
        return np.zeros(1)
    grid = np.linspace(0.0, float(end), max(points, 2))
    if end < points:
        grid = np.unique(np.round(grid))
    return grid


def training_curve(
    runs: Sequence[tuple[ArrayLike, ArrayLike, float]],
    grid: ArrayLike,
    statistic: Statistic = "mean",
    *,
    reps: int = DEFAULT_REPS,
    confidence: float = CONFIDENCE,
    seed: int = BOOTSTRAP_SEED,
) -> CurveBand:
    """The thesis's training curve: each run's training-episode metric as a piecewise-constant
    function of environment steps (the value of the last finished episode), read at ``grid`` and
    aggregated across runs with a bootstrap band.

    Args:
        runs: per run ``(episode_end_steps, values, steps_reached)``.
        grid: environment steps [steps].
    """
    at = np.asarray(grid, dtype=np.float64)
    matrix = np.array([piecewise_constant(xs, vs, at, end) for xs, vs, end in runs])
    return curve_band(
        at, matrix.reshape(len(runs), at.shape[0]), statistic,
        reps=reps, confidence=confidence, seed=seed,
    )  # fmt: skip


__all__ = [
    "BOOTSTRAP_SEED",
    "CONFIDENCE",
    "DEFAULT_REPS",
    "CurveBand",
    "Estimate",
    "PlotsExtraMissingError",
    "Statistic",
    "curve_band",
    "interval_estimate",
    "iqm",
    "mean",
    "median",
    "piecewise_constant",
    "probability_of_improvement",
    "step_grid",
    "training_curve",
]
