"""Studies (``sumo-rl-drive study``): the file and its errors, expansion into runs and the
override precedence, arms (their errors, folders and commands), the shipped study files, a real
tiny study with local workers (killed and started again, one run's summary removed, a failing
run) and one through a local Ray."""

from __future__ import annotations

import importlib.util
import json
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest
import yaml

from sumo_rl_drive.cli import build_parser, main
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.experiments.distill import DistillSpec
from sumo_rl_drive.experiments.hyperparams import train_dir
from sumo_rl_drive.experiments.local_runner import run_local
from sumo_rl_drive.experiments.run import parse_overrides
from sumo_rl_drive.experiments.runfiles import RunPaths
from sumo_rl_drive.experiments.study import (
    ArmSpec,
    StudyError,
    StudyFileNotFoundError,
    flatten_overrides,
    load_study,
    log_path,
    study_dir,
    train_command,
    validate_study,
)

CC, LK, LKP = "CruiseControl-v0", "LaneKeeping-v0", "LaneKeepingPixels-v0"
# Small networks, an early first update and a tiny buffer: real gradient steps in seconds.
TINY: dict[str, Any] = {
    "learning_starts": 100,
    "batch_size": 16,
    "buffer_size": 1000,
    "policy_kwargs": {"net_arch": [32]},
}
# Passes validation, crashes when the model is built: MultiInputPolicy on a Box observation.
CRASH = {f"{CC}/dqn": {"policy": "MultiInputPolicy"}}
HEADER = "# study "


def study(**changes: Any) -> dict[str, Any]:
    """A tiny valid study (CruiseControl-v0 has 280-step episodes), with ``changes``."""
    data: dict[str, Any] = {
        "name": "tiny",
        "tasks": [CC],
        "algos": ["sac"],
        "seeds": [0],
        "steps": 300,
        "eval_every": 150,
        "eval_episodes": 1,
        "overrides": {"*": TINY},
    }
    return data | changes


def write(tmp_path: Path, data: dict[str, Any] | str, name: str = "study.yaml") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False))
    return path


def load_error(tmp_path: Path, data: dict[str, Any] | str) -> tuple[Path, str]:
    path = write(tmp_path, data)
    with pytest.raises(StudyError) as info:
        load_study(path)
    return path, str(info.value)


# --- the file and its errors -----------------------------------------------------------------


def test_unknown_key_names_the_file_and_the_key_and_lists_the_known_keys(tmp_path: Path) -> None:
    path, msg = load_error(tmp_path, study(step=10))
    assert str(path) in msg and "step: unknown key" in msg
    assert "known keys: name, tasks, algos, seeds, steps, eval_every" in msg
    _, msg = load_error(tmp_path, study(resources={"cores": 2}))
    assert "resources.cores: unknown key (known keys: cpus, gpus)" in msg


def test_unknown_task_and_algorithm_list_the_known_ones(tmp_path: Path) -> None:
    path, msg = load_error(tmp_path, study(tasks=[CC, "Parking-v0"]))
    assert str(path) in msg and "tasks: unknown task 'Parking-v0'" in msg
    assert "known tasks: CruiseControl-v0, AdaptiveCruiseControl-v0" in msg
    _, msg = load_error(tmp_path, study(algos=["sac", "ppo"]))
    assert "algos: unknown algorithm 'ppo'; known: dqn, double_dqn, qrdqn, iqn" in msg


def test_a_bad_override_fails_at_load(tmp_path: Path) -> None:
    path, msg = load_error(tmp_path, study(overrides={"*": TINY, "sac": {"batch_size": 0}}))
    assert str(path) in msg and "hyperparameters do not resolve" in msg
    assert f"{CC}/sac with overrides '*', 'sac'" in msg and "batch_size" in msg
    _, msg = load_error(tmp_path, study(overrides={CC: {"learning_rat": 1e-3}}))
    assert "learning_rat: unknown key" in msg
    _, msg = load_error(tmp_path, study(overrides={"td3": {"batch_size": 8}}))
    assert "overrides: key 'td3' is not '*', an algorithm of this study (sac)" in msg


def test_other_invalid_values(tmp_path: Path) -> None:
    _, msg = load_error(tmp_path, study(seeds=[0, 1, 0]))
    assert "seeds: seed listed more than once: 0" in msg
    _, msg = load_error(tmp_path, study(steps=0))
    assert "steps: expected a positive integer, got 0" in msg
    _, msg = load_error(tmp_path, study(tasks=[CC, LK], steps={CC: 100}))
    assert f"steps: no value for {LK}" in msg
    _, msg = load_error(tmp_path, study(eval_episodes={LK: 3, "*": 1}))
    assert f"eval_episodes: key '{LK}' is not a task of this study" in msg
    _, msg = load_error(tmp_path, study(device="tpu"))
    assert "device:" in msg


def test_not_a_mapping_not_yaml_and_a_missing_file(tmp_path: Path) -> None:
    path, msg = load_error(tmp_path, "- CruiseControl-v0\n- sac\n")
    assert msg == f"{path}: expected a mapping of study settings, got list"
    path, msg = load_error(tmp_path, "name: [unclosed\n")
    assert msg.startswith(f"{path}: not valid YAML")
    missing = tmp_path / "nope.yaml"
    with pytest.raises(StudyFileNotFoundError, match="study file not found: .*nope.yaml"):
        load_study(missing)
    assert issubclass(StudyFileNotFoundError, FileNotFoundError)


def test_the_cli_reports_a_bad_study_file_with_exit_code_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["study", str(tmp_path / "nope.yaml")]) == 2
    assert "study file not found" in capsys.readouterr().out
    path = write(tmp_path, study(algos=["ppo"]))
    assert main(["study", str(path), "--dry-run"]) == 2
    assert "unknown algorithm 'ppo'" in capsys.readouterr().out


# --- arms ------------------------------------------------------------------------------------


def cpu_arm(**changes: Any) -> dict[str, Any]:
    """An arm of one LaneKeepingPixels-v0 sac run on the CPU profile, with ``changes``."""
    data: dict[str, Any] = {
        "name": "cpu",
        "tasks": [LKP],
        "algos": ["sac"],
        "seeds": [0],
        "hyperparameters": "cpu",
        "steps": 600,
        "overrides": {"*": {"pretrained_encoder": {"frames": 300, "epochs": 1}}},
    }
    return data | changes


def student_arm(**changes: Any) -> dict[str, Any]:
    """An arm of one LaneKeepingPixels-v0 sac DAgger student of the baseline, with ``changes``."""
    data: dict[str, Any] = {
        "name": "student",
        "tasks": [LKP],
        "algos": ["sac"],
        "seeds": [0],
        "teacher": {"teacher": "baseline", "labels": 300, "iterations": 1},
    }
    return data | changes


def test_arm_errors_name_the_arm_and_the_key(tmp_path: Path) -> None:
    path, msg = load_error(tmp_path, study(arms=[cpu_arm(stepz=10)]))
    assert str(path) in msg and "arms.cpu.stepz: unknown key (known keys: name, tasks," in msg
    assert "hyperparameters, teacher)" in msg
    _, msg = load_error(tmp_path, study(arms=[student_arm(teacher={"teacher": "x", "lables": 3})]))
    assert (
        "arms.student.teacher.lables: unknown key (known keys: teacher, labels, iterations" in msg
    )
    _, msg = load_error(tmp_path, study(arms=[student_arm(teacher={"teacher": "x", "labels": 0})]))
    assert "arms.student.teacher.labels: Input should be greater than 0" in msg
    _, msg = load_error(tmp_path, study(arms=[student_arm(tasks=[LKP, CC])]))  # a vector task
    assert "arms.student: arm 'student' has a teacher, which trains a pixel student" in msg
    assert f"{CC} is not a pixel task (pixel tasks: {LKP}" in msg
    _, msg = load_error(tmp_path, study(arms=[student_arm(steps=100)]))
    assert "arm 'student' has a teacher: its budget is teacher.labels x" in msg
    _, msg = load_error(tmp_path, study(arms=[cpu_arm(steps=None)]))
    assert "arms.cpu: arm 'cpu': give steps (or a teacher)" in msg
    _, msg = load_error(tmp_path, study(arms=[cpu_arm(), student_arm(name="cpu")]))
    assert "arms: arm name listed more than once: cpu" in msg
    _, msg = load_error(tmp_path, study(arms=[cpu_arm(name="my arm")]))
    assert "arms.my arm.name: String should match pattern" in msg
    _, msg = load_error(tmp_path, study(arms=[cpu_arm(overrides={"td3": {}})]))
    assert "arms.cpu.overrides: key 'td3' is not '*', an algorithm of this study (sac)" in msg


def test_a_bad_profile_is_refused_and_an_arm_resolves_with_its_own(tmp_path: Path) -> None:
    _, msg = load_error(tmp_path, study(arms=[cpu_arm(hyperparameters="gpu")]))
    assert "arms.cpu.hyperparameters: 'gpu' is neither a profile (thesis, cpu) nor a folder" in msg
    _, msg = load_error(tmp_path, study(hyperparameters=str(tmp_path / "nope")))
    assert "hyperparameters: '" in msg and "nope' is neither a profile" in msg
    # the arm's file is the CPU profile's: pretrained_encoder is a key of it (not of train/)
    bad = cpu_arm(overrides={"*": {"pretrained_encoder": {"frames": 0}}})
    _, msg = load_error(tmp_path, study(arms=[bad]))
    assert "hyperparameters do not resolve" in msg and f"arm cpu: {LKP}/sac with overrides" in msg
    assert "pretrained_encoder" in msg
    _, msg = load_error(
        tmp_path, study(tasks=[LKP], hyperparameters="thesis", overrides=bad["overrides"])
    )
    assert f"\n{LKP}/sac with overrides '*'" in msg  # the grid's thesis file has no encoder
    # a student's files must not normalize observations (distillation refuses it)
    _, msg = load_error(tmp_path, study(arms=[student_arm(hyperparameters="cpu")]))
    assert f"arm student: {LKP}/sac: normalize_observations is not supported" in msg
    folder = tmp_path / "files"  # a folder of files works like a profile
    (folder / CC).mkdir(parents=True)
    (folder / CC / "sac.yaml").write_text((train_dir() / CC / "sac.yaml").read_text())
    spec = validate_study(study(hyperparameters=str(folder)))
    assert spec.runs()[0].hyperparameter_root == str(folder)


def test_arm_runs_go_to_their_own_folders_with_their_commands(tmp_path: Path) -> None:
    folder_teacher = student_arm(
        name="from-run",
        seeds=[1, 2],
        teacher={"teacher": "runs/teacher", "labels": 200, "iterations": 2, "epochs": 2,
                 "beta": [1.0, 0.0], "finetune_steps": 100},
    )  # fmt: skip
    spec = validate_study(
        study(hyperparameters="cpu", arms=[cpu_arm(), student_arm(), folder_teacher])
    )
    out = tmp_path / "out"
    runs = spec.all_runs(out)
    assert [r.spec for r in runs[:1]] == list(spec.runs())  # the grid first, unchanged
    assert [(r.arm, r.label) for r in runs] == [
        (None, f"{CC}/sac/seed0"),
        ("cpu", f"arms/cpu/{LKP}/sac/seed0"),
        ("student", f"arms/student/{LKP}/sac/seed0"),
        ("from-run", f"arms/from-run/{LKP}/sac/seed1"),
        ("from-run", f"arms/from-run/{LKP}/sac/seed2"),
    ]
    assert runs[1].folder == out / "arms" / "cpu" / LKP / "sac" / "seed0"
    assert runs[1].log == out / "arms" / "cpu" / LKP / "sac" / "seed0.log"
    assert runs[2].teacher == DistillSpec(teacher="baseline", labels=300, iterations=1)
    assert [r.spec.steps for r in runs[2:]] == [300, 500, 500]  # labels x iterations + finetune

    def flags(cmd: list[str]) -> dict[str, list[str]]:
        got: dict[str, list[str]] = {}
        for i, arg in enumerate(cmd[:-1]):
            if arg.startswith("--") and not cmd[i + 1].startswith("--"):
                got.setdefault(arg, []).append(cmd[i + 1])
        return got

    grid, cpu, student, from_run, _ = (flags(r.command()) for r in runs)
    assert grid["--hyperparameters"] == ["cpu"] and grid["--out"] == [str(out.absolute())]
    assert cpu["--hyperparameters"] == ["cpu"] and "--teacher" not in cpu
    assert cpu["--out"] == [str((out / "arms" / "cpu").absolute())]
    assert "pretrained_encoder.frames=300" in cpu["--set"]
    assert "--hyperparameters" not in student and "--distill" not in student
    assert (student["--teacher"], student["--labels"], student["--iterations"]) == (
        ["baseline"], ["300"], ["1"]
    )  # fmt: skip
    assert student["--out"] == [str((out / "arms" / "student").absolute())]
    assert from_run["--teacher"] == [str(Path("runs/teacher").absolute())]
    assert from_run["--finetune-steps"] == ["100"]
    assert sorted(from_run["--distill"]) == ["beta=[1.0, 0.0]", "epochs=2"]
    # the command parses back into the same distillation (train --teacher's own parsing)
    args = build_parser().parse_args(runs[3].args())
    settings = {"teacher": args.teacher, "labels": args.labels, "iterations": args.iterations,
                "finetune_steps": args.finetune_steps, **parse_overrides(args.distill)}  # fmt: skip
    teacher = str(Path("runs/teacher").absolute())  # made absolute: trials run elsewhere
    assert runs[3].teacher is not None
    assert DistillSpec(**settings) == runs[3].teacher.model_copy(update={"teacher": teacher})
    assert args.out == str((out / "arms" / "from-run").absolute()) and args.resume


def test_dry_run_lists_the_arm_runs_after_the_grid(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    path = write(tmp_path, study(arms=[cpu_arm(), student_arm()]))
    done = RunPaths(out / "arms" / "student" / LKP / "sac" / "seed0").result
    done.parent.mkdir(parents=True)
    done.write_text("{}")
    assert main(["study", str(path), "--out", str(out), "--dry-run"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 3 and f"--out {out} " in lines[0]
    assert "--hyperparameters cpu" in lines[1] and f"--out {out / 'arms' / 'cpu'} " in lines[1]
    assert lines[2].startswith("# finished, skipped: ") and "--teacher baseline" in lines[2]
    assert isinstance(load_study(path).arm("cpu"), ArmSpec)


# --- expansion, overrides, commands ----------------------------------------------------------


def test_runs_expand_tasks_algos_seeds_with_per_task_budgets() -> None:
    spec = validate_study(
        study(
            tasks=[CC, LK],
            algos=["sac", "dqn"],
            seeds=[3, 7],
            steps={CC: 1000, "*": 2000},
            eval_episodes={LK: 4, "*": 2},
            resources={"cpus": 2},
        )
    )
    runs = spec.runs()
    assert [(r.task, r.algo, r.seed) for r in runs] == [
        (t, a, s) for t in (CC, LK) for a in ("sac", "dqn") for s in (3, 7)
    ]
    assert {r.task: r.steps for r in runs} == {CC: 1000, LK: 2000}
    assert {r.task: r.eval_episodes for r in runs} == {CC: 2, LK: 4}
    assert all(r.eval_every == 150 and r.torch_threads == 2 and r.n_envs == 1 for r in runs)


def test_overrides_apply_from_the_least_to_the_most_specific_scope() -> None:
    levels = {
        "*": {"learning_starts": 1, "policy_kwargs": {"net_arch": [32]}},
        "tqc": {"learning_starts": 2, "policy_kwargs": {"n_quantiles": 5}},
        CC: {"learning_starts": 3},
        f"{CC}/tqc": {"learning_starts": 4, "policy_kwargs": {"n_critics": 3}},
    }
    spec = validate_study(study(tasks=[CC, LK], algos=["sac", "tqc"], overrides=levels))
    got = {(r.task, r.algo): r.overrides for r in spec.runs()}
    assert got[CC, "tqc"] == {
        "learning_starts": 4,
        "policy_kwargs": {"net_arch": [32], "n_quantiles": 5, "n_critics": 3},
    }
    assert got[CC, "sac"]["learning_starts"] == 3
    assert got[LK, "tqc"]["learning_starts"] == 2
    assert got[LK, "sac"] == {"learning_starts": 1, "policy_kwargs": {"net_arch": [32]}}
    assert spec.override_scopes(CC, "tqc") == ("*", "tqc", CC, f"{CC}/tqc")


def test_the_command_is_train_with_flattened_overrides_and_resume(tmp_path: Path) -> None:
    spec = validate_study(study(resources={"cpus": 3}, baseline=False))
    run = spec.runs()[0]
    cmd = train_command(run, tmp_path / "out")
    assert cmd[:4] == [sys.executable, "-m", "sumo_rl_drive.cli", "train"]
    assert cmd[-2:] == ["--resume", "--no-progress"]
    assert "--no-baseline" in cmd
    flag = {cmd[i]: cmd[i + 1] for i in range(4, len(cmd) - 1) if cmd[i].startswith("--")}
    assert flag["--threads"] == "3" and flag["--out"] == str((tmp_path / "out").absolute())
    assert flag["--steps"] == "300" and flag["--eval-every"] == "150"
    sets = [cmd[i + 1] for i, arg in enumerate(cmd) if arg == "--set"]
    assert "policy_kwargs.net_arch=[32]" in sets
    assert parse_overrides(sets) == run.overrides
    odd = {"ent_coef": "auto_0.1", "s": "1e-3", "x": None, "lr": 1e-3, "n": {"a": {"b": [1]}}}
    assert parse_overrides(flatten_overrides(odd)) == odd


def test_dry_run_prints_every_command_and_marks_finished_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    path = write(tmp_path, study(seeds=[0, 1]))
    done = RunPaths(out / CC / "sac" / "seed1").result
    done.parent.mkdir(parents=True)
    done.write_text("{}")
    assert main(["study", str(path), "--out", str(out), "--dry-run"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2 and "--seed 0" in lines[0] and "--resume" in lines[0]
    assert lines[1].startswith("# finished, skipped: ") and "--seed 1" in lines[1]
    assert not (out / CC / "sac" / "seed0").exists()


def test_shipped_study_files_load_and_resolve() -> None:
    files = sorted((train_dir() / "studies").glob("*.yaml"))
    assert {f.stem for f in files} >= {"smoke", "thesis", "cpu"}
    specs = {f.stem: load_study(f) for f in files}  # resolves every (task, algo) pair
    smoke = specs["smoke"]
    assert len(smoke.runs()) == 8
    assert [a.name for a in smoke.arms] == ["cpu-profile", "student"]
    assert smoke.arm("cpu-profile").hyperparameters == "cpu"
    assert smoke.arm("student").teacher == DistillSpec(teacher="baseline", labels=300, iterations=1)
    assert len(smoke.all_runs("runs")) == 10
    thesis = specs["thesis"]
    assert len(thesis.tasks) == 11 and len(thesis.algos) == 8 and len(thesis.seeds) == 5
    assert thesis.per_task("eval_episodes", "Navigation-v0") == 30
    assert thesis.per_task("eval_episodes", "AdaptiveNavigation-v0") == 30
    assert all(5 <= thesis.per_task("eval_episodes", t) <= 10 for t in thesis.tasks[:9])
    assert thesis.per_task("steps", "ObstacleAvoidance-v0") > 1_300_000
    assert thesis.per_task("steps", "AdaptiveNavigation-v0") > 2_500_000
    cpu = specs["cpu"]
    assert set(cpu.tasks) == {CC, LK} and set(cpu.algos) == {"sac", "tqc", "dqn", "iqn"}
    assert len(cpu.runs()) == 24
    every = specs["all-tasks-cpu"]  # issue 22's study: all eleven tasks, 3 seeds, the arms
    assert list(every.tasks) == list(ENVS) and set(every.algos) == {"sac", "tqc", "iqn", "dqn"}
    assert len(every.seeds) == 3 and every.hyperparameters == "cpu"
    assert [a.name for a in every.arms] == [
        "claims-ddpg-td3",
        "claims-qrdqn",
        "claims-double-dqn",
        "students",
        "students-navigation",
    ]
    assert all(a.teacher is not None for a in every.arms if a.name.startswith("students"))
    assert len(every.runs()) == 132 and len(every.all_runs("runs")) == 162


def test_ray_without_the_scale_extra_is_a_clear_error(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from sumo_rl_drive.experiments.ray_runner import run_ray

    monkeypatch.setitem(sys.modules, "ray", None)  # import ray raises ImportError
    with pytest.raises(RuntimeError, match="'scale' extra"):
        run_ray(validate_study(study()), tmp_path)


# --- real studies ----------------------------------------------------------------------------


def _mtime(path: Path) -> int:
    return path.stat().st_mtime_ns


def _train_processes(out: Path) -> list[int]:
    """Pids of live processes whose command line names ``out`` (the study's trainings)."""
    pids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmdline = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()
            except OSError:
                continue
            if "sumo_rl_drive.cli train" in cmdline and f"--out {out} " in cmdline:
                pids.append(int(entry.name))
    return pids


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="uses /proc and prctl")
def test_a_killed_study_started_again_finishes_only_what_is_missing(tmp_path: Path) -> None:
    out = tmp_path / "out"
    path = write(tmp_path, study(seeds=[0, 1], steps=450))
    spec = load_study(path)
    seed0, seed1 = (RunPaths(out / CC / "sac" / f"seed{s}") for s in (0, 1))
    cli = [sys.executable, "-m", "sumo_rl_drive.cli", "study", str(path), "--out", str(out)]
    proc = subprocess.Popen(cli, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:  # one worker: seed 0 finishes, then seed 1 is killed after its first checkpoint
        deadline = time.monotonic() + 120
        while not (seed1.root / "checkpoints" / "state.json").exists():
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)
    finally:
        proc.wait()
    assert seed0.result.exists() and not seed1.result.exists()
    deadline = time.monotonic() + 30  # the orphaned training gets SIGTERM (PR_SET_PDEATHSIG)
    while _train_processes(out) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not _train_processes(out)
    first = _mtime(seed0.result)

    report = run_local(spec, out, workers=2)
    assert [o.status for o in report.outcomes] == ["skipped", "finished"]
    assert _mtime(seed0.result) == first
    assert "resuming from the checkpoint" in log_path(spec.runs()[1], out).read_text()
    assert len(json.loads(seed1.versions.read_text())) == 2  # started, resumed

    seed1.result.unlink()  # the summary lost: only that run trains again
    again = run_local(spec, out, workers=2)
    assert [(o.label, o.status) for o in again.outcomes] == [
        (f"{CC}/sac/seed0", "skipped"),
        (f"{CC}/sac/seed1", "finished"),
    ]
    assert _mtime(seed0.result) == first and seed1.result.exists()
    logs = [log_path(r, out).read_text().count(HEADER) for r in spec.runs()]
    assert logs == [1, 3]


def test_a_failing_run_is_reported_while_the_others_finish(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "out"
    path = write(tmp_path, study(algos=["sac", "dqn"], overrides={"*": TINY} | CRASH))
    rc = main(["study", str(path), "--workers", "2", "--out", str(out)])
    text = capsys.readouterr().out
    assert rc == 1
    assert RunPaths(out / CC / "sac" / "seed0").result.exists()
    dqn_log = out / CC / "dqn" / "seed0.log"
    assert not RunPaths(out / CC / "dqn" / "seed0").result.exists()
    assert f"FAILED {CC}/dqn/seed0 (exit 1, log {dqn_log})" in text
    assert "1 finished, 0 skipped, 1 failed" in text and "'Box' object has no attribute" in text
    report = json.loads((out / ".studies" / "tiny" / "report.json").read_text())
    assert [o["status"] for o in report["outcomes"]] == ["finished", "failed"]


@pytest.mark.skipif(
    importlib.util.find_spec("ray") is None,
    reason="ray is not installed (the 'scale' extra: pip install 'sumo-rl-drive[scale]')",
)
def test_a_study_through_a_local_ray(tmp_path: Path) -> None:
    from sumo_rl_drive.experiments.ray_runner import run_ray

    out = tmp_path / "out"
    spec = validate_study(study(algos=["sac", "dqn"], overrides={"*": TINY} | CRASH))
    report = run_ray(spec, out, workers=2, max_failures=1)
    sac, dqn = report.outcomes
    assert (sac.status, sac.attempts) == ("finished", 1)
    assert (dqn.status, dqn.attempts) == ("failed", 2)  # retried once, then reported
    assert dqn.log.read_text().count(HEADER) == 2
    assert "'Box' object has no attribute" in dqn.error
    result = json.loads(RunPaths(sac.folder).result.read_text())
    assert result["steps"] == 300
    assert report.exit_code == 1
    ray_dir = study_dir(spec, out) / "ray"
    assert any(ray_dir.iterdir())  # Ray's trial folders: in the study folder ...
    assert {p.name for p in sac.folder.iterdir()} <= {  # ... not in the run folder
        "config.yaml", "versions.json", "episodes.csv", "evaluations.csv",
        "evaluation_episodes.csv", "checkpoints", "tb", "model.zip", "result.json", "discarded",
    }  # fmt: skip
    again = run_ray(spec.model_copy(update={"algos": ("sac",)}), out)  # finished: no trial
    assert [o.status for o in again.outcomes] == ["skipped"]
