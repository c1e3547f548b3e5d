"""Aggregate statistics: IQM, bootstrap intervals, probability of improvement, piecewise-constant
training curves, each against a hand computation."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from sumo_rl_drive.experiments import aggregate
from sumo_rl_drive.experiments.aggregate import (
    Estimate,
    PlotsExtraMissingError,
    curve_band,
    interval_estimate,
    iqm,
    mean,
    median,
    piecewise_constant,
    probability_of_improvement,
    step_grid,
    training_curve,
)

REPS = 300


def test_point_estimates_by_hand() -> None:
    assert iqm([1, 2, 3, 4]) == pytest.approx(2.5)  # 25 % cut from each end: mean(2, 3)
    assert iqm([4, 1, 3, 2]) == pytest.approx(2.5)  # order does not matter
    assert iqm([1, 2, 3, 4, 5, 6, 7, 100]) == pytest.approx(4.5)  # mean(3, 4, 5, 6)
    assert mean([1, 2, 3, 4, 5, 6, 7, 100]) == pytest.approx(16.0)
    assert median([1, 2, 3, 4, 5, 6, 7, 100]) == pytest.approx(4.5)
    assert iqm([[1, 2], [3, 4]]) == pytest.approx(2.5)  # runs x tasks: over all scores


def test_interval_contains_the_point_and_is_reproducible() -> None:
    values = [0.1, 0.2, 0.3, 0.4]
    first = interval_estimate(values, reps=REPS)
    assert first.point == pytest.approx(0.25) and first.n == 4
    assert first.low <= first.point <= first.high
    assert 0.1 <= first.low < first.high <= 0.4  # resampled IQMs lie within the scores
    assert interval_estimate(values, reps=REPS) == first  # the fixed bootstrap seed
    wide = interval_estimate([0.0, 0.0, 10.0, 10.0], reps=REPS)
    assert wide.high - wide.low > first.high - first.low
    assert first.format(".2f") == f"0.25 [{first.low:.2f}, {first.high:.2f}]"


def test_bootstrap_ignores_and_keeps_the_global_generator() -> None:
    # rliable 1.2 resamples with np.random's global state: the estimate seeds it itself
    values = [0.3, 0.1, 0.9, 0.4, 0.2]
    np.random.seed(123)
    first = interval_estimate(values, reps=REPS)
    np.random.seed(7)
    expected_next = np.random.rand()
    np.random.seed(7)
    assert interval_estimate(values, reps=REPS) == first
    assert probability_of_improvement(values, [0.25], reps=REPS) == probability_of_improvement(
        values, [0.25], reps=REPS
    )
    assert np.random.rand() == expected_next  # the caller's global state is given back


def test_interval_of_one_seed_is_the_value() -> None:
    assert interval_estimate([0.7], reps=50) == Estimate(0.7, 0.7, 0.7, 1)


def test_interval_of_the_mean_by_statistic() -> None:
    est = interval_estimate([1.0, 2.0, 3.0, 10.0], "mean", reps=REPS)
    assert est.point == pytest.approx(4.0) and est.low < 4.0 < est.high


@pytest.mark.parametrize("bad", [[], [1.0, float("nan")], [[[1.0]]]])
def test_bad_scores_are_refused(bad: list[object]) -> None:
    with pytest.raises(ValueError):
        interval_estimate(bad, reps=10)  # type: ignore[arg-type]


def test_probability_of_improvement() -> None:
    better, worse = [5.0, 6.0, 7.0, 8.0], [1.0, 2.0, 3.0]
    up = probability_of_improvement(better, worse, reps=REPS)
    assert up.point == pytest.approx(1.0) and up.low == pytest.approx(1.0) and up.n == 4
    assert probability_of_improvement(worse, better, reps=REPS).point == pytest.approx(0.0)
    assert probability_of_improvement(worse, worse, reps=REPS).point == pytest.approx(0.5)
    # by hand: of the 2 x 2 pairs, (3 > 2) wins, (3 = 3) ties, (1 < 2), (1 < 3) lose: 1.5 / 4
    mixed = probability_of_improvement([1.0, 3.0], [2.0, 3.0], reps=REPS)
    assert mixed.point == pytest.approx(0.375) and mixed.low <= 0.375 <= mixed.high


def test_piecewise_constant_by_hand() -> None:
    grid = [0, 9, 10, 15, 20, 25, 30, 31]
    got = piecewise_constant([10, 20], [1.0, 3.0], grid, end=30)
    np.testing.assert_array_equal(got, [np.nan, np.nan, 1, 1, 3, 3, 3, np.nan])
    # unordered events are ordered; of two at one step, the one written last holds
    got = piecewise_constant([20, 10, 20], [3.0, 1.0, 5.0], [10, 20, 21])
    np.testing.assert_array_equal(got, [1.0, 5.0, np.nan])
    assert np.isnan(piecewise_constant([], [], [0, 1])).all()


def test_training_curve_mean_across_runs_by_hand() -> None:
    # run A: episodes end at 10 (0.5) and 20 (1.5), reached 30; run B: at 5 (1.0), reached 15
    runs = [([10, 20], [0.5, 1.5], 30.0), ([5], [1.0], 15.0)]
    grid = [0, 5, 10, 15, 20, 30]
    band = training_curve(runs, grid, reps=REPS)
    np.testing.assert_array_equal(band.runs, [0, 1, 2, 2, 1, 1])
    expected = [np.nan, 1.0, 0.75, 0.75, 1.5, 1.5]
    np.testing.assert_allclose(band.center, expected)
    ok = np.isfinite(band.center)
    assert (band.low[ok] <= band.center[ok] + 1e-12).all()
    assert (band.high[ok] >= band.center[ok] - 1e-12).all()
    # where both runs count, the band spans the two runs' values
    np.testing.assert_allclose(band.low[2:4], [0.5, 0.5])
    np.testing.assert_allclose(band.high[2:4], [1.0, 1.0])
    np.testing.assert_allclose(band.low[[1, 4, 5]], band.center[[1, 4, 5]])  # one run: no band


def test_band_is_constant_where_the_curves_are() -> None:
    # rliable resamples every point apart; equal columns share one estimate, so no flicker
    rng = np.random.default_rng(0)
    steps = rng.normal(size=(5, 4))
    matrix = np.repeat(steps, 50, axis=1)  # 4 stretches of 50 equal points
    band = curve_band(np.arange(200), matrix, reps=REPS)
    for stretch in range(4):
        part = slice(50 * stretch, 50 * (stretch + 1))
        assert np.unique(band.low[part]).size == 1 and np.unique(band.high[part]).size == 1
        assert band.center[part][0] == pytest.approx(steps[:, stretch].mean())
        assert band.low[part][0] < band.center[part][0] < band.high[part][0]


def test_curve_band_iqm_and_median() -> None:
    matrix = np.array([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [4.0, 40.0]])
    assert curve_band([0, 1], matrix, "iqm", reps=REPS).center.tolist() == [2.5, 2.5]
    assert curve_band([0, 1], matrix, "median", reps=REPS).center.tolist() == [2.5, 2.5]
    assert curve_band([0, 1], matrix, "mean", reps=REPS).center.tolist() == [2.5, 11.5]


def test_step_grid() -> None:
    grid = step_grid(50_000, 400)
    assert grid[0] == 0 and grid[-1] == 50_000 and grid.size == 400
    small = step_grid(300, 400)
    assert small.tolist() == list(range(301))
    assert step_grid(0).tolist() == [0.0]


def test_missing_plots_extra_is_named(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "rliable", None)  # import rliable fails as if absent
    with pytest.raises(PlotsExtraMissingError, match="'plots' extra"):
        aggregate.iqm([1.0, 2.0])
    assert issubclass(PlotsExtraMissingError, RuntimeError)  # the CLI prints it as one line
