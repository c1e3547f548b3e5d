"""Distillation by DAgger (``sumo-rl-drive train --teacher``): labels from the teacher, the
nearest discrete action, resume, the run folder as any run's, fine-tuning, bad teachers."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from pydantic import ValidationError

from sumo_rl_drive.cli import main
from sumo_rl_drive.envs import env_id
from sumo_rl_drive.envs.observations import VECTORS, VectorObservation
from sumo_rl_drive.experiments.distill import (
    DistillError,
    DistillSpec,
    RunTeacher,
    collect,
    distill_path,
    distill_run,
    make_teacher,
    prefill,
)
from sumo_rl_drive.experiments.distill_data import Dataset, nearest_discrete
from sumo_rl_drive.experiments.evaluation import eval_seeds, evaluate_model
from sumo_rl_drive.experiments.hyperparams import make_model
from sumo_rl_drive.experiments.policy import load_run_policy
from sumo_rl_drive.experiments.run import RunResult, RunSpec, train_run
from sumo_rl_drive.experiments.runfiles import RunPaths, read_csv

TASK = "LaneKeepingPixels-v0"
# a small student: the thesis architecture with fewer units, a small buffer
SMALL: dict[str, Any] = {
    "buffer_size": 2000,
    "batch_size": 16,
    "learning_starts": 0,
    "policy_kwargs": {"net_arch": [32], "features_extractor_kwargs": {"cnn_output_dim": 32}},
}


class VectorTeacher:
    """A fixed teacher: its steering is a function of the observation's vector alone, so the
    label of a stored row can be recomputed from the row."""

    def reset(self, env: Any) -> None:
        pass

    @staticmethod
    def action_of(vector: np.ndarray) -> np.ndarray:
        return np.array([np.tanh(float(np.sum(vector)) * 0.3)], np.float32)

    def act(self, env: Any, obs: Any) -> np.ndarray:
        return self.action_of(obs["vector"])

    def identity(self) -> dict[str, Any]:
        return {"kind": "test", "rule": "tanh(0.3 * sum(vector))"}


def _rows(env: Any, model: Any, n: int, beta: float) -> Dataset:
    data = Dataset(10_000)
    student = (lambda obs: model.predict(obs, deterministic=True)[0]) if model else None
    got = collect(env, VectorTeacher(), student, n, beta, 1, np.random.default_rng(0), 60)
    data.extend(got.rows)
    return data


@pytest.mark.parametrize("algo", ["sac", "dqn"])
def test_labels_are_the_teachers_actions_at_the_stored_states(algo: str) -> None:
    action_type = "discrete" if algo == "dqn" else "continuous"
    env = gym.make(env_id(TASK), action_type=action_type)
    try:
        model = make_model(TASK, algo, env=env, seed=0, **SMALL)
        data = _rows(env, model, 150, beta=0.5)
    finally:
        env.close()
    a = data.arrays
    assert len(data) == 150
    assert 0 < a["student_drove"].sum() < 150  # both drove
    wanted = np.stack([VectorTeacher.action_of(v) for v in a["obs:vector"]])
    np.testing.assert_array_equal(a["teacher"], wanted)
    assert a["obs:image"].dtype == np.uint8 and a["obs:vector"].dtype == np.float32
    assert a["last"][-1] and a["last"].sum() >= 150 // 60  # episodes cut after 60 steps
    if algo == "sac":
        np.testing.assert_array_equal(a["label"], wanted)
        teacher_rows = ~a["student_drove"]
        np.testing.assert_array_equal(a["action"][teacher_rows], wanted[teacher_rows])
        return
    table = env.unwrapped.action_spec.table  # type: ignore[attr-defined]
    for controls, target, label in zip(a["controls"], wanted, a["label"], strict=True):
        results = np.clip(controls.astype(np.float64) + table, -1.0, 1.0)
        distance = np.abs(results[:, 0] - target[0])
        assert distance[label] == pytest.approx(distance.min(), abs=1e-9)
    # the controls are those the executed actions led to: consecutive rows of an episode
    for i in range(len(data) - 1):
        if not a["last"][i]:
            expected = np.clip(a["controls"][i] + table[a["action"][i]], -1.0, 1.0)
            np.testing.assert_allclose(a["controls"][i + 1], expected, atol=1e-6)


def test_nearest_discrete_prefers_no_step_at_the_limit() -> None:
    table = np.array([[-0.1], [-0.01], [0.0], [0.01], [0.1]])
    assert nearest_discrete(table, np.array([0.0]), np.array([0.5])) == 4
    assert nearest_discrete(table, np.array([0.0]), np.array([-0.004])) == 2
    assert nearest_discrete(table, np.array([1.0]), np.array([1.0])) == 2
    assert nearest_discrete(table, np.array([0.3]), np.array([0.2])) == 0


def test_prefill_puts_the_collected_transitions_in_the_replay_buffer() -> None:
    env = gym.make(env_id(TASK))
    try:
        model = make_model(TASK, "sac", env=env, seed=0, **SMALL)
        data = _rows(env, None, 130, beta=1.0)
    finally:
        env.close()
    pairs = list(data.transitions())
    added = prefill(model, data)
    assert added == len(pairs) and 0 < added < len(data)  # cut episodes lose their last step
    buffer: Any = model.replay_buffer
    assert buffer.pos == added
    for k, (row, after) in enumerate(pairs[:20]):
        np.testing.assert_array_equal(
            buffer.observations["image"][k, 0], data.arrays["obs:image"][row]
        )
        np.testing.assert_array_equal(
            buffer.next_observations["image"][k, 0], data.arrays["obs:image"][after]
        )
        assert buffer.rewards[k, 0] == data.arrays["reward"][row]


class KilledError(RuntimeError):
    pass


def _kill_after_first(iteration: int) -> None:
    if iteration == 0:
        raise KilledError("killed after the first iteration")


def _weights(folder: Path) -> dict[str, th.Tensor]:
    return load_run_policy(folder).model.policy.state_dict()


def test_a_killed_student_resumes_and_the_folder_is_a_run(tmp_path: Path) -> None:
    run = RunSpec(task=TASK, algo="sac", seed=3, eval_episodes=2, overrides=SMALL,
                  baseline=False, torch_threads=1)  # fmt: skip
    spec = DistillSpec(teacher="baseline", labels=150, iterations=2, epochs=2,
                       batch_size=32, beta=(1.0, 0.5))  # fmt: skip
    whole = distill_run(run, spec, tmp_path / "whole")
    with pytest.raises(KilledError):
        distill_run(run, spec, tmp_path / "killed", on_iteration=_kill_after_first)
    paths = RunPaths(run.folder(tmp_path / "killed"))
    assert not paths.result.exists() and paths.checkpoint_model(150).is_file()
    assert (paths.checkpoints / "dataset_150.npz").is_file()
    with pytest.raises(DistillError, match="unfinished run"):
        distill_run(run, spec, tmp_path / "killed")
    with pytest.raises(DistillError, match="other settings"):
        distill_run(run, spec.model_copy(update={"epochs": 3}), tmp_path / "killed", resume=True)
    resumed = distill_run(run, spec, tmp_path / "killed", resume=True)
    assert resumed.final == {**whole.final, "wall_s": resumed.final["wall_s"]}
    a, b = _weights(Path(whole.folder)), _weights(Path(resumed.folder))
    assert a.keys() == b.keys() and all(th.equal(a[k], b[k]) for k in a)
    rows = read_csv(distill_path(paths))
    assert [(r["env_steps"], r["iteration"], r["beta"]) for r in rows] == [
        ("150", "0", "1.0"), ("300", "1", "0.5")
    ]  # fmt: skip
    assert [r["loss"] for r in rows] == [r["loss"] for r in read_csv(distill_path(
        RunPaths(Path(whole.folder))))]  # fmt: skip
    assert [int(r["env_steps"]) for r in read_csv(paths.evaluations)] == [150, 300]
    # the run folder: result.json, the policy loads and evaluates to the recorded result
    result = json.loads(paths.result.read_text())
    assert result["status"] == "finished" and result["steps"] == 300
    assert result["distill"]["labels"] == 300
    assert result["distill"]["teacher"] == {"kind": "baseline", "task": TASK}
    assert result["distill"]["teacher_eval"]["termination_rate"] == 0.0
    assert json.loads(paths.versions.read_text()).__len__() == 2
    policy = load_run_policy(paths.root)
    assert policy.task == TASK and policy.env_steps == 300
    ev = evaluate_model(policy.model, TASK, eval_seeds(2))
    assert ev.mean_reward_per_step == pytest.approx(result["final"]["reward_per_step"])
    again = distill_run(run, spec, tmp_path / "killed", resume=True)
    assert again.skipped and again.final == RunResult.read(paths).final
    import yaml

    config = yaml.safe_load(paths.config.read_text())
    assert config["distill"]["labels"] == 150 and config["labels"] == 300
    assert config["teacher"]["kind"] == "baseline" and config["run"]["steps"] == 300


def test_dqn_student_with_rl_finetuning(tmp_path: Path) -> None:
    run = RunSpec(task=TASK, algo="dqn", seed=0, eval_episodes=1, eval_every=1000,
                  overrides=SMALL, baseline=False, torch_threads=1)  # fmt: skip
    spec = DistillSpec(teacher="baseline", labels=120, iterations=1, epochs=1, finetune_steps=30)
    result = distill_run(run, spec, tmp_path)
    paths = RunPaths(Path(result.folder))
    steps = [int(r["env_steps"]) for r in read_csv(paths.evaluations)]
    assert steps[0] == 120 and len(steps) == 2 and 150 <= steps[1] < 160  # DQN learns every 4
    assert result.steps == steps[1] and paths.checkpoint_buffer(steps[1]).is_file()
    assert paths.episodes.is_file()  # fine-tuning records its training episodes there
    assert load_run_policy(paths.root).action_type == "discrete"


def test_a_vector_sibling_run_teaches_on_its_own_observation(tmp_path: Path) -> None:
    vector_run = RunSpec(task="LaneKeeping-v0", algo="sac", steps=200, eval_every=200,
                         eval_episodes=1, baseline=False,
                         overrides={"learning_starts": 100, "batch_size": 16})  # fmt: skip
    folder = Path(train_run(vector_run, tmp_path, progress=False).folder)
    teacher = make_teacher(str(folder), TASK)
    assert isinstance(teacher, RunTeacher) and teacher.identity()["observation"] == "vector"
    assert teacher.identity()["task"] == "LaneKeeping-v0"
    policy = load_run_policy(folder)
    act = policy.act_fn()
    sibling = VectorObservation(VECTORS["lane_keeping"])
    env = gym.make(env_id(TASK))
    inner: Any = env.unwrapped
    try:
        obs, _ = env.reset(seed=5)
        for _ in range(20):
            want = np.asarray(act(sibling.observe(inner.state)), np.float32)
            got = teacher.act(env, obs)
            np.testing.assert_allclose(got, np.clip(want, -1, 1))
            obs, *_ = env.step(got)
    finally:
        env.close()


def test_bad_teachers_and_tasks_are_refused(tmp_path: Path, capsys: Any) -> None:
    with pytest.raises(DistillError, match="no such run folder"):
        make_teacher(str(tmp_path / "missing"), TASK)
    other = tmp_path / "other"
    other.mkdir()
    with pytest.raises(DistillError, match="not a run folder"):
        make_teacher(str(other), TASK)
    (other / "config.yaml").write_text(
        "run: {task: CruiseControl-v0, algo: sac}\nhyperparameters: {}\n"
    )
    with pytest.raises(DistillError, match="trained on CruiseControl-v0: not supported"):
        make_teacher(str(other), TASK)
    run = RunSpec(task="LaneKeeping-v0", algo="sac")
    with pytest.raises(DistillError, match="LaneKeeping-v0 is not a pixel task"):
        distill_run(run, DistillSpec(teacher="baseline"), tmp_path)
    with pytest.raises(ValidationError):
        DistillSpec(teacher="baseline", epoch=3)  # type: ignore[call-arg]
    with pytest.raises(ValidationError, match="probability"):
        DistillSpec(teacher="baseline", beta=(1.0, 1.5))
    code = main(["train", "--task", TASK, "--teacher", str(tmp_path / "missing"),
                 "--out", str(tmp_path / "runs")])  # fmt: skip
    assert code == 2 and "no such run folder" in capsys.readouterr().out


def test_cli_distils_with_the_baseline(tmp_path: Path, capsys: Any) -> None:
    code = main(["train", "--task", TASK, "--algo", "sac", "--teacher", "baseline",
                 "--labels", "200", "--iterations", "1", "--eval-episodes", "1",
                 "--threads", "1", "--out", str(tmp_path)])  # fmt: skip
    assert code == 0
    out = capsys.readouterr().out
    assert "teacher (baseline)" in out and "sac student (200 steps)" in out
    paths = RunPaths(tmp_path / TASK / "sac" / "seed0")
    for path in (paths.config, paths.evaluations, paths.model, paths.result, paths.state):
        assert path.is_file(), path
    assert len(read_csv(distill_path(paths))) == 1


def test_a_privileged_teacher_acts_on_the_privileged_observation(tmp_path: Path) -> None:
    import yaml

    from sumo_rl_drive.experiments.runfiles import run_dir

    folder = run_dir(tmp_path, TASK, "sac", 0)
    folder.mkdir(parents=True)
    trained_on = gym.make(env_id(TASK), observation="privileged")
    try:
        from stable_baselines3 import SAC

        model = SAC("MlpPolicy", trained_on, seed=0, buffer_size=100)
        model.save(folder / "model.zip")
    finally:
        trained_on.close()
    settings = {"run": {"task": TASK, "algo": "sac", "observation": "privileged"},
                "hyperparameters": {"action_type": "continuous"}}  # fmt: skip
    (folder / "config.yaml").write_text(yaml.safe_dump(settings))
    teacher = make_teacher(str(folder), TASK)
    assert teacher.identity()["observation"] == "privileged"
    env = gym.make(env_id(TASK))
    inner: Any = env.unwrapped
    try:
        obs, _ = env.reset(seed=2)
        for _ in range(10):
            want = model.predict(inner.privileged_observation(), deterministic=True)[0]
            got = teacher.act(env, obs)
            np.testing.assert_allclose(got, want, rtol=1e-6)
            obs, *_ = env.step(got)
    finally:
        env.close()


def test_the_baseline_teacher_of_obstacle_avoidance_reacts_within_the_students_view() -> None:
    """Its labels must be explainable from the image: the baseline changes lanes at 80 m, the
    teacher once the obstacle is 5 m inside the 50 m view; other tasks' teachers keep their
    controller as it is."""
    from sumo_rl_drive.baselines.tasks import ObstacleAvoidanceBaseline

    oa = "ObstacleAvoidance-v0"
    teacher = make_teacher("baseline", oa)
    assert teacher.identity() == {"kind": "baseline", "task": oa, "limited_to_view": True}
    env = gym.make(env_id(oa))
    try:
        env.reset(seed=0)
        teacher.reset(env)
        controller = teacher.controller  # type: ignore[attr-defined]
        assert isinstance(controller, ObstacleAvoidanceBaseline)
        assert controller.trigger == 45.0 < ObstacleAvoidanceBaseline.TRIGGER
    finally:
        env.close()
    assert make_teacher("baseline", TASK).identity() == {"kind": "baseline", "task": TASK}


def test_balanced_batches_draw_rare_labels_as_often_as_common_ones() -> None:
    """900 rows of straight driving (steer 0) and 100 of a lane change (steer 0.3): balance 1
    draws both about equally, balance 0 keeps the epoch a permutation (as before)."""
    from sumo_rl_drive.experiments.distill_data import Dataset

    labels = np.zeros((1000, 1), np.float32)
    labels[900:] = 0.3
    data = Dataset(1000, {"label": labels, "reward": np.zeros(1000, np.float32)})
    rng = np.random.default_rng(0)
    w = data.label_weights(1.0)
    assert w.sum() == pytest.approx(1.0)
    assert w[950] == pytest.approx(9 * w[0])
    drawn = np.concatenate(list(data.batches(64, rng, balance=1.0)))
    assert len(drawn) == 1000
    assert 0.4 < float((drawn >= 900).mean()) < 0.6
    plain = np.concatenate(list(data.batches(64, rng)))
    assert sorted(plain.tolist()) == list(range(1000))
    discrete = Dataset(10, {"label": np.array([0] * 8 + [3, 3]), "reward": np.zeros(10)})
    assert discrete.label_weights(1.0)[9] == pytest.approx(4 * discrete.label_weights(1.0)[0])
