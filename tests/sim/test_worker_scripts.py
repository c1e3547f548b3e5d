"""Workers start without importing the user's main module: a plain script without a main guard,
a notebook (a real Jupyter kernel) and a ``python -c`` one-liner can each make several envs
(the second and third run their SUMO in worker processes) and run the experiment layer, whose
evaluation env is such a second env."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

SCRIPT = """
import gymnasium as gym
import sumo_rl_drive
print("body", flush=True)  # printed once: no worker runs this file again
envs = [gym.make(f"sumo_rl_drive/{t}") for t in
        ("CruiseControl-v0", "LaneKeeping-v0", "Navigation-v0")]
for seed, env in enumerate(envs):
    env.reset(seed=seed)
    for _ in range(20):
        if any(env.step(env.action_space.sample())[2:4]):
            env.reset()
print("in worker:", [env.unwrapped.session.in_worker for env in envs])
for env in envs:
    env.close()
"""


def _run(args: list[str], cwd: Path) -> str:
    done = subprocess.run(
        [sys.executable, *args], cwd=cwd, capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout


def test_plain_script_without_main_guard_makes_three_envs(tmp_path: Path) -> None:
    script = tmp_path / "plain.py"
    script.write_text(SCRIPT)
    out = _run([str(script)], tmp_path)
    assert out.count("body") == 1
    assert "in worker: [False, True, True]" in out


def test_one_liner_makes_three_envs(tmp_path: Path) -> None:
    out = _run(["-c", SCRIPT], tmp_path)
    assert out.count("body") == 1 and "in worker: [False, True, True]" in out


def test_plain_script_trains_a_run(tmp_path: Path) -> None:
    script = tmp_path / "train.py"
    script.write_text(
        "from sumo_rl_drive.experiments import RunSpec, train_run\n"
        "print('body', flush=True)\n"
        "spec = RunSpec(task='CruiseControl-v0', algo='dqn', steps=300, eval_every=150,\n"
        "               eval_episodes=1, overrides={'learning_starts': 100})\n"
        f"result = train_run(spec, {str(tmp_path / 'runs')!r}, progress=False)\n"
        "print('evaluated', result.final['env_steps'], result.baseline['episodes'])\n"
    )
    out = _run([str(script)], tmp_path)
    assert out.count("body") == 1
    assert "evaluated 300 1" in out


def test_notebook_makes_three_envs(tmp_path: Path) -> None:
    """The same cells in a real Jupyter kernel (whose ``__main__`` has no file at all)."""
    import nbclient  # the dev extra's: a missing one is a failure, not a skip
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(SCRIPT)]
    nbclient.NotebookClient(
        nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    ).execute()
    out = "".join(o.get("text", "") for o in nb.cells[0].outputs if o.output_type == "stream")
    assert out.count("body") == 1 and "in worker: [False, True, True]" in out
