"""``sumo-rl-drive report``: run folders written by hand (known IQMs, a partial run, odd folders),
the report end to end (tables, PNGs, report.md), every bad-folder error, and a report over a real
tiny run of ``sumo-rl-drive train``."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from sumo_rl_drive.cli import main
from sumo_rl_drive.experiments.aggregate import interval_estimate
from sumo_rl_drive.experiments.figures import evaluation_curve, training_band
from sumo_rl_drive.experiments.report import Report, ReportError, write_report
from sumo_rl_drive.experiments.runfiles import (
    EPISODE_FIELDS,
    EVALUATION_FIELDS,
    CsvLog,
    RunPaths,
    run_dir,
)
from sumo_rl_drive.experiments.runset import METRICS, discover_runs

REPS = 200
CC, NAV = "CruiseControl-v0", "Navigation-v0"
BASELINE = {
    "episodes": 2, "mean_reward_per_step": 0.35, "termination_rate": 0.0, "mean_return": 98.0,
    "mean_length": 280.0, "success_rate": 0.0,
}  # fmt: skip


def write_run(
    root: Path,
    task: str,
    algo: str,
    seed: int,
    evals: list[tuple[int, float, float, float]],
    episodes: list[tuple[int, float, int]],
    *,
    finished: bool = True,
    success: list[float] | None = None,
) -> Path:
    """A run folder as ``sumo-rl-drive train`` writes it: ``evals`` are (env_steps, wall_s,
    reward_per_step, termination_rate), ``episodes`` (env_steps, return, length)."""
    paths = RunPaths(run_dir(root, task, algo, seed))
    paths.root.mkdir(parents=True)
    run = {"task": task, "algo": algo, "seed": seed, "steps": 1000, "n_envs": 1,
           "eval_every": 500, "eval_episodes": 2}  # fmt: skip
    config = {"run": run, "hyperparameters": {"learning_rate": 3e-4}, "eval_seeds": [1000, 1001]}
    paths.config.write_text(yaml.safe_dump(config, sort_keys=False))
    log = CsvLog(paths.evaluations, EVALUATION_FIELDS)
    for i, (step, wall, rps, term) in enumerate(evals):
        log.append({
            "env_steps": step, "wall_s": wall, "episodes": 2, "mean_return": rps * 280,
            "reward_per_step": rps, "termination_rate": term,
            "success_rate": success[i] if success else 0.0, "mean_length": 280.0, "eval_s": 1.0,
        })  # fmt: skip
    log.close()
    log = CsvLog(paths.episodes, EPISODE_FIELDS)
    for i, (step, ret, length) in enumerate(episodes):
        log.append({
            "episode": i, "env_steps": step, "env_index": 0, "return": ret, "length": length,
            "terminated": False, "truncated": True, "success": False, "wall_s": step / 100,
        })  # fmt: skip
    log.close()
    if finished:
        last = evals[-1]
        final = {"env_steps": last[0], "reward_per_step": last[2], "termination_rate": last[3]}
        result = {"status": "finished", "task": task, "algo": algo, "seed": seed,
                  "steps": last[0], "wall_s": last[1], "final": final, "best": final,
                  "baseline": BASELINE}  # fmt: skip
        paths.result.write_text(json.dumps(result))
    return paths.root


SAC_FINAL = [0.1, 0.2, 0.3, 0.4]  # IQM 0.25
SAC_TERM = [0.0, 0.0, 0.5, 1.0]  # IQM mean(0, 0.5) = 25 %
DQN_FINAL = [-0.4, -0.3, -0.2, -0.1]  # IQM -0.25; seed 3 partial: its last evaluation at 500


def write_study(root: Path) -> Path:
    """Two algorithms x 4 seeds on CruiseControl (dqn seed 3 partial), one on Navigation, and
    two things that are not runs."""
    for seed in range(4):
        # sac seed s: episodes of return per step 0.1 (s + 1) ending at 300, 0.2 (s + 1) at 700
        episodes = [(300, 30.0 * (seed + 1), 300), (700, 80.0 * (seed + 1), 400)]
        write_run(
            root, CC, "sac", seed,
            [(0, 0.0, 0.0, 1.0), (500, 10.0 * (seed + 1), SAC_FINAL[seed] / 2, 1.0),
             (1000, 20.0 * (seed + 1), SAC_FINAL[seed], SAC_TERM[seed])],
            episodes,
        )  # fmt: skip
        evals = [(0, 0.0, 0.0, 1.0), (500, 5.0, DQN_FINAL[seed], 1.0)]
        if seed < 3:
            evals.append((1000, 10.0, DQN_FINAL[seed], 1.0))
        write_run(root, CC, "dqn", seed, evals, [(280, -28.0, 280)], finished=seed < 3)
    for seed, rate in enumerate([0.5, 1.0]):
        write_run(
            root, NAV, "sac", seed, [(0, 0.0, 0.0, 1.0, ), (500, 3.0, 0.5, 0.0)],
            [(200, 20.0, 200)], success=[0.0, rate],
        )  # fmt: skip
    (root / "notes.txt").write_text("not a task\n")
    (root / CC / "sac" / "old_try").mkdir()
    return root


@pytest.fixture
def study(tmp_path: Path) -> Path:
    return write_study(tmp_path / "runs")


@pytest.fixture(scope="module")
def drawn(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Report]:
    """The study and its report with figures, made once for the tests that only read them."""
    root = write_study(tmp_path_factory.mktemp("drawn") / "runs")
    return root, write_report(root, reps=REPS)


def _row(markdown: str, start: str) -> str:
    rows = [line for line in markdown.splitlines() if line.startswith(start)]
    assert len(rows) == 1, (start, rows)
    return rows[0]


def _ci(values: list[float], spec: str = ".3f") -> str:
    est = interval_estimate(values, reps=REPS)
    if spec == "%":
        return f"{est.point:.0%} [{est.low:.0%}, {est.high:.0%}]"
    return f"{est.point:{spec}} [{est.low:{spec}}, {est.high:{spec}}]"


def test_discovery_loads_runs_and_notes_odd_folders(study: Path) -> None:
    # what sumo-rl-drive study writes beside the runs is known: no note
    (study / ".studies" / "smoke").mkdir(parents=True)
    (study / ".studies" / "smoke" / "report.json").write_text("{}")
    (study / CC / "sac" / "seed0.log").write_text("a run's log\n")
    arm = study / "arms" / "student"  # a study's arm: a runs folder of its own
    shutil.copytree(study / CC / "sac" / "seed0", arm / CC / "sac" / "seed0")
    (arm / CC / "sac" / "seed0.log").write_text("a run's log\n")
    assert [(r.task, r.seed) for r in discover_runs(arm).runs] == [(CC, 0)]
    assert not discover_runs(arm).notes
    runset = discover_runs(study)
    assert runset.tasks() == [CC, NAV]
    by_algo = runset.of_task(CC)
    assert list(by_algo) == ["dqn", "sac"] and [r.seed for r in by_algo["sac"]] == [0, 1, 2, 3]
    dqn3 = by_algo["dqn"][3]
    assert not dqn3.finished and dqn3.steps_reached == 500 and dqn3.baseline is None
    sac0 = by_algo["sac"][0]
    assert sac0.finished and sac0.baseline is not None and sac0.baseline.reward_per_step == 0.35
    np.testing.assert_allclose(sac0.evaluations.reward_per_step, [0.0, 0.05, 0.1])
    np.testing.assert_allclose(sac0.episodes.values(METRICS["reward_per_step"]), [0.1, 0.2])
    notes = " ".join(runset.notes)
    assert f"{study / 'notes.txt'}: a file where task folders" in notes
    assert f"{study / CC / 'sac' / 'old_try'}: a folder that is not a seed<S>" in notes
    assert len(runset.notes) == 2


def test_training_curve_of_the_fixture_by_hand(study: Path) -> None:
    sac = discover_runs(study).of_task(CC)["sac"]
    band = training_band(sac, METRICS["reward_per_step"], 1000, reps=REPS)
    assert band.x[0] == 0 and band.x[-1] == 1000 and band.x.size >= 400
    # mean over seeds of 0.1 (s + 1) = 0.25 from step 300, of 0.2 (s + 1) = 0.5 from 700
    expected = np.where(band.x < 300, np.nan, np.where(band.x < 700, 0.25, 0.5))
    np.testing.assert_allclose(band.center, expected)
    np.testing.assert_array_equal(band.runs, np.where(band.x < 300, 0, 4))
    late = band.x >= 700
    assert (band.low[late] <= 0.5).all() and (band.high[late] >= 0.5).all()
    assert (band.low[late] >= 0.2).all() and (band.high[late] <= 0.8).all()  # within the seeds


def test_learning_curve_against_time_holds_finished_runs(study: Path) -> None:
    runs = discover_runs(study).of_task(CC)
    # sac seed s: checkpoints at 0, 10 (s + 1), 20 (s + 1) s; all finished
    by_time = evaluation_curve(runs["sac"], "reward_per_step", "wall_s", hold_finished=True)
    assert by_time.x[-1] == 80 and by_time.runs[-1] == 4
    assert by_time.center[-1] == pytest.approx(0.25)  # the mean of the four final values
    # at 30 s: seed 0 its final 0.1 (held), seed 1 its 20 s value 0.2 / 2, seed 2 its 30 s value
    # 0.3 / 2, seed 3 still its 0 s value 0.0
    at_30 = int(np.searchsorted(by_time.x, 30, side="right")) - 1
    assert by_time.center[at_30] == pytest.approx((0.1 + 0.1 + 0.15 + 0.0) / 4)
    plain = evaluation_curve(runs["sac"], "reward_per_step", "wall_s")
    assert plain.runs[-1] == 1 and plain.center[-1] == pytest.approx(0.4)  # seed 3 alone
    # dqn seed 3 is partial (last checkpoint at 5 s): it leaves the mean right after 5 s
    dqn = evaluation_curve(runs["dqn"], "reward_per_step", "wall_s", hold_finished=True)
    after = int(np.searchsorted(dqn.x, 5.0, side="right"))
    assert dqn.x[after] == np.nextafter(5.0, np.inf)
    assert dqn.runs[after - 1] == 4 and dqn.runs[after] == 3
    assert dqn.center[after] == pytest.approx(-0.3)
    # against steps: the union of checkpoints, the partial run gone after its last one
    by_steps = evaluation_curve(runs["dqn"], "reward_per_step")
    assert by_steps.x.tolist() == [0, 500, 1000] and by_steps.runs.tolist() == [4, 4, 3]
    assert by_steps.center.tolist() == pytest.approx([0.0, -0.25, -0.3])


def _assert_image(path: Path, colors: list[tuple[int, int, int]], least: int = 100) -> None:
    import matplotlib.image

    image = matplotlib.image.imread(path)
    assert image.ndim == 3 and image.shape[0] >= 300 and image.shape[1] >= 500, image.shape
    rgb = np.round(image[..., :3] * 255).astype(int)
    ink = (rgb < 250).any(axis=-1).mean()
    assert 0.02 < ink < 0.6, f"{path}: {ink:.1%} of the pixels drawn"
    assert len(np.unique(rgb.reshape(-1, 3), axis=0)) > 50
    for color in colors:  # each algorithm's line is drawn in its color
        near = (np.abs(rgb - np.array(color)) <= 8).all(axis=-1).sum()
        assert near > least, f"{path}: {near} pixels of {color}"


BLUE, ORANGE = (31, 119, 180), (255, 127, 14)  # matplotlib C0 (dqn), C1 (sac)


def test_report_end_to_end(drawn: tuple[Path, Report]) -> None:
    study, report = drawn
    out = study / "report"
    assert report.markdown == out / "report.md"
    text = report.markdown.read_text()
    kinds = {p.name for p in report.figures}
    cc = {f"{CC}_{k}.png" for k in ("learning_steps", "learning_wall", "training_steps")}
    assert cc | {f"{CC}_termination.png", f"{NAV}_success.png"} <= kinds
    assert f"{CC}_success.png" not in kinds  # success rates only for navigation tasks
    for path in report.figures:
        assert f"](figures/{path.name})" in text
        _assert_image(path, [BLUE, ORANGE] if CC in path.name else [ORANGE])

    sac = _row(text, "| sac | 4 | 1,000 |")
    assert f"| {_ci(SAC_FINAL)} | {_ci(SAC_TERM, '%')} |" in sac
    assert sac.count("0.250 [") == 1 and "| 25% [" in sac
    dqn = _row(text, "| dqn | 4 (partial: seed 3) | 500–1,000 |")
    assert f"| {_ci(DQN_FINAL)} |" in dqn and "-0.250 [" in dqn and "| 100% [100%, 100%] |" in dqn
    assert "| baseline controller (2 episodes) | – | – | 0.350 | 0% |" in text
    assert "| sac | dqn | 1.00 [1.00, 1.00] | 4 / 4 |" in text  # clearly separated
    assert _row(text, "| dqn | 3 | partial | 500 / 1,000 |").endswith("| 1 | 5 (last checkpoint) |")
    nav = _row(text, "| sac | 2 | 500 | 0.500 [0.500, 0.500] | 0% [0%, 0%] |")
    assert nav.endswith(f"| {_ci([0.5, 1.0], '%')} |")
    assert "notes.txt" in text and "old_try" in text  # the odd things are reported


def test_tables_of_mean_return_are_reproducible(study: Path) -> None:
    first = write_report(study, study.parent / "a", "mean_return", reps=REPS, figures=False)
    text = first.markdown.read_text()
    assert first.figures == () and "![" not in text
    assert f"| {_ci([280 * v for v in SAC_FINAL], '.1f')} |" in _row(text, "| sac | 4 |")
    assert "| baseline controller (2 episodes) | – | – | 98.0 | 0% |" in text
    again = write_report(study, study.parent / "b", "mean_return", reps=REPS, figures=False)
    assert again.markdown.read_text() == text  # the bootstrap seed is fixed
    # a run that has started but not reached its first evaluation: listed, not aggregated
    fresh = run_dir(study, NAV, "dqn", 0)
    fresh.mkdir(parents=True)
    config = yaml.safe_load((run_dir(study, NAV, "sac", 0) / "config.yaml").read_text())
    config["run"]["algo"] = "dqn"
    (fresh / "config.yaml").write_text(yaml.safe_dump(config))
    text = write_report(study, study.parent / "c", reps=REPS, figures=False).markdown.read_text()
    assert "| dqn | 0 (not evaluated yet: seed 0) | – | – | – | – |" in text
    assert "| dqn | 0 | partial | 0 / 1,000 | – | – | – | 0 | – |" in text


def _break(root: Path, what: str) -> str:
    """Break the fixture in one way; the expected message."""
    run = run_dir(root, CC, "sac", 1)
    paths = RunPaths(run)
    if what == "no config":
        paths.config.unlink()
        return f"{run}: a run folder without config.yaml"
    if what == "config list":
        paths.config.write_text("- 1\n- 2\n")
        return f"{paths.config}: not a run configuration (no 'run' section)"
    if what == "config no seed":
        data = yaml.safe_load(paths.config.read_text())
        del data["run"]["seed"]
        paths.config.write_text(yaml.safe_dump(data))
        return f"{paths.config}: not a run configuration (run.seed is None"
    if what == "config not yaml":
        paths.config.write_text("run: [unclosed\n")
        return f"{paths.config}: not YAML"
    if what == "config elsewhere":
        data = yaml.safe_load(paths.config.read_text())
        data["run"]["seed"] = 7
        paths.config.write_text(yaml.safe_dump(data))
        return f"{paths.config}: a run of {CC}/sac/seed7 in the folder {CC}/sac/seed1"
    if what == "header":
        text = paths.episodes.read_text().replace("return,", "ret,", 1)
        paths.episodes.write_text(text)
        return f"{paths.episodes}: line 1: header"
    if what == "row":
        lines = paths.evaluations.read_text().splitlines()
        lines[2] = lines[2].replace(lines[2].split(",")[4], "abc", 1)
        paths.evaluations.write_text("\n".join(lines) + "\n")
        return f"{paths.evaluations}: line 3: column 'reward_per_step': 'abc' is not a number"
    if what == "short row":
        with open(paths.episodes, "a") as handle:
            handle.write("2,900,0\n")
        return f"{paths.episodes}: line 4: 3 cells, expected 9"
    if what == "result":
        paths.result.write_text("{not json")
        return f"{paths.result}: not a run result"
    raise AssertionError(what)


BREAKS = ["no config", "config list", "config no seed", "config not yaml", "config elsewhere",
          "header", "row", "short row", "result"]  # fmt: skip


@pytest.mark.parametrize("what", BREAKS)
def test_bad_run_folders_are_one_line_errors(study: Path, what: str) -> None:
    expected = _break(study, what)
    with pytest.raises(ReportError) as info:
        write_report(study, reps=REPS)
    message = str(info.value)
    assert message.startswith(expected) and "\n" not in message
    assert isinstance(info.value, ValueError)


def test_missing_empty_and_misplaced_folders(tmp_path: Path, study: Path) -> None:
    with pytest.raises(ReportError, match=re.escape(f"{tmp_path / 'nope'}: no such folder")):
        write_report(tmp_path / "nope")
    (tmp_path / "empty").mkdir()
    with pytest.raises(ReportError, match="holds no run"):
        write_report(tmp_path / "empty")
    with pytest.raises(ReportError, match="looks like a task folder: pass the folder above it"):
        write_report(study / CC)
    with pytest.raises(ReportError, match="it is a run folder itself"):
        write_report(run_dir(study, CC, "sac", 0))
    with pytest.raises(ReportError, match="unknown metric 'speed'"):
        write_report(study, metric="speed")
    (tmp_path / "fresh" / CC / "sac" / "seed0").mkdir(parents=True)
    (tmp_path / "fresh" / CC / "sac" / "seed0" / "config.yaml").write_text(
        (run_dir(study, CC, "sac", 0) / "config.yaml").read_text()
    )
    with pytest.raises(ReportError, match="no run has an evaluation yet"):
        write_report(tmp_path / "fresh")


def test_cli_prints_a_bad_folder_as_one_error(
    study: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    expected = _break(study, "row")
    assert main(["report", str(study), "--reps", "10"]) == 2
    printed = " ".join(capsys.readouterr().out.split())
    assert printed.startswith("error:") and expected in printed


def test_report_over_a_real_tiny_run(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    runs = tmp_path / "runs"
    assert main([
        "train", "--task", CC, "--algo", "sac", "--seed", "0", "--steps", "300",
        "--eval-every", "150", "--eval-episodes", "1", "--no-progress", "--out", str(runs),
        "--set", "learning_starts=100", "--set", "batch_size=16", "--set", "buffer_size=1000",
        "--set", "policy_kwargs.net_arch=[32]",
    ]) == 0  # fmt: skip
    (runs / "notes.txt").write_text("not a run\n")
    assert main(["report", str(runs), "--reps", str(REPS)]) == 0
    printed = " ".join(capsys.readouterr().out.split())
    assert f"not read: {runs / 'notes.txt'}: a file where task folders" in printed
    assert f"report over 1 run (0 partial) of 1 task(s): {runs / 'report' / 'report.md'}" in printed
    result = json.loads((run_dir(runs, CC, "sac", 0) / "result.json").read_text())
    text = (runs / "report" / "report.md").read_text()
    final = result["final"]
    row = _row(text, "| sac | 1 | 300 |")
    rps = f"{final['reward_per_step']:.3f}"
    assert f"| {rps} [{rps}, {rps}] |" in row  # one seed: the interval is the value
    base = result["baseline"]
    assert (
        f"| baseline controller (1 episode) | – | – | {base['mean_reward_per_step']:.3f} |" in text
    )
    for kind in ("learning_steps", "learning_wall", "training_steps", "termination"):
        path = runs / "report" / "figures" / f"{CC}_{kind}.png"
        assert f"](figures/{path.name})" in text
        _assert_image(path, [BLUE], least=20)  # one short training episode: a short line
