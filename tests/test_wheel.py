"""The package as a user installs it: the wheel, built from a copy of this checkout (its tracked
and untracked-but-not-ignored files, as a clone or the Docker build context has them), installed
with its dependencies under ``requirements.lock`` into a fresh venv (which then holds nothing
the lock does not pin), and used from an unrelated
folder: every task (the multi-agent ones too) made and stepped, a short training run, a bundled
study listed, ``sumo-rl-drive --help``. The wheel carries exactly the top-level ``scenarios/``,
``networks/`` and ``train/`` files (one source of truth; the test fails when they drift apart).

The install takes 1-2 minutes on the 2-core development machine (pip's cache holds the
dependencies; bytecode is not compiled); it reads them wherever ``make setup`` reads them.
"""

from __future__ import annotations

import importlib.metadata
import json
import os
import shutil
import subprocess
import sys
import zipfile
from collections.abc import Iterator
from pathlib import Path

import pytest
from packaging.utils import canonicalize_name

from sumo_rl_drive.common.resources import DATA_FOLDERS
from tests.helpers import REPO
from tests.helpers.lock import PROJECT, locked_versions

NOT_DATA = (".py", ".pyc")  # scripts beside the data (train/generate.py, networks/tools/)


def _checkout_files() -> list[str]:
    """The checkout's files a clone would have plus the untracked ones not ignored."""
    if not (REPO / ".git").exists() or shutil.which("git") is None:
        pytest.skip("not a git checkout")
    out = subprocess.run(
        ["git", "-C", str(REPO), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        capture_output=True, check=True,
    ).stdout  # fmt: skip
    return [name for name in out.decode().split("\0") if name]


def _copy_checkout(dest: Path) -> None:
    for name in _checkout_files():
        src, dst = REPO / name, dest / name
        if not src.is_symlink() and not src.exists():
            continue  # deleted in the work tree, not yet committed
        dst.parent.mkdir(parents=True, exist_ok=True)
        if src.is_symlink():
            os.symlink(os.readlink(src), dst)
        else:
            shutil.copy2(src, dst)


def _clean_env() -> dict[str, str]:
    """This process's environment without what would point the venv back at the checkout."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("SUMO_RL_DRIVE_")}
    env.pop("PYTHONPATH", None)
    env.pop("VIRTUAL_ENV", None)
    return env


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The wheel built from a copy of the checkout by pip with this venv's setuptools (the
    lock's: no build isolation, which would take whatever setuptools is newest)."""
    src = tmp_path_factory.mktemp("source")
    _copy_checkout(src)
    dist = tmp_path_factory.mktemp("dist")
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--quiet", "--no-deps", "--no-build-isolation",
         "-w", str(dist), str(src)],
        check=True, env=_clean_env(), cwd=dist,
    )  # fmt: skip
    (found,) = dist.glob("sumo_rl_drive-*.whl")
    return found


@pytest.fixture(scope="module")
def venv(wheel: Path, tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A fresh venv with the wheel and its dependencies (removed afterwards: 2.3 GB)."""
    root = tmp_path_factory.mktemp("venv")
    subprocess.run([sys.executable, "-m", "venv", str(root)], check=True)
    py = root / "bin" / "python"
    lock = str(REPO / "requirements.lock")
    for what in (["pip", "setuptools"], [str(wheel)]):  # the venv's own pip first, as Docker does
        subprocess.run(
            [str(py), "-m", "pip", "install", "--quiet", "--no-compile", "-c", lock, *what],
            check=True, env=_clean_env(), cwd=root,
        )  # fmt: skip
    yield root
    # removing 2.3 GB of small files takes a minute on a busy disk: let it run on its own
    subprocess.Popen(
        ["rm", "-rf", str(root)],
        start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip


def test_the_installed_wheel_holds_only_locked_versions(venv: Path) -> None:
    """Every distribution the wheel's install brought is the lock's, at the lock's version."""
    listed = subprocess.run(
        [str(venv / "bin" / "python"), "-m", "pip", "list", "--format=json"],
        check=True, capture_output=True, text=True, env=_clean_env(),
    ).stdout  # fmt: skip
    pins = locked_versions()
    have = {canonicalize_name(d["name"]): d["version"] for d in json.loads(listed)}
    assert have.pop(PROJECT) == importlib.metadata.version(PROJECT)
    off = sorted(f"{n}=={v} (locked: {pins.get(n)})" for n, v in have.items() if pins.get(n) != v)
    assert off == [], "the wheel's install took versions the lock does not name"
    assert {"torch", "libsumo", "stable-baselines3"} <= set(have)


def test_wheel_carries_exactly_the_top_level_data(wheel: Path) -> None:
    """Each file of scenarios/, networks/ and train/ (but the scripts) is in the wheel under
    sumo_rl_drive/data/, byte for byte, and the wheel holds no other data file there."""
    with zipfile.ZipFile(wheel) as zf:
        packed = {
            name.removeprefix("sumo_rl_drive/data/"): zf.read(name)
            for name in zf.namelist()
            if name.startswith("sumo_rl_drive/data/")
        }
    authored = {
        f"{folder}/{path.relative_to(REPO / folder).as_posix()}": path.read_bytes()
        for folder in DATA_FOLDERS
        for path in sorted((REPO / folder).rglob("*"))
        if path.is_file() and path.suffix not in NOT_DATA and "__pycache__" not in path.parts
    }
    assert authored, "no data files found"
    assert sorted(set(authored) - set(packed)) == [], "files the wheel lacks"
    assert sorted(set(packed) - set(authored)) == [], "files in the wheel but not in the checkout"
    differ = [name for name in authored if authored[name] != packed[name]]
    assert differ == []
    for folder in DATA_FOLDERS:
        link = REPO / "sumo_rl_drive" / "data" / folder
        assert link.is_symlink() and os.readlink(link) == f"../../{folder}", link


USE = """
import sys
from pathlib import Path

import gymnasium as gym
import sumo_rl_drive
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.scenario import scenarios_dir
from sumo_rl_drive.experiments.hyperparams import train_dir
from sumo_rl_drive.sim.netfile import networks_dir

site = Path(sumo_rl_drive.__file__).parent
assert site.is_relative_to(Path(sys.prefix)), (site, sys.prefix)
for folder in (scenarios_dir(), networks_dir(), train_dir()):
    assert folder.is_relative_to(site), folder
for task in ENVS:
    env = gym.make(f"sumo_rl_drive/{task}")
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs), task
    for _ in range(5):
        env.step(env.action_space.sample())
    env.close()
    print("made", task)

from sumo_rl_drive.multiagent import MULTIAGENT_ENVS, parallel_env

for task in MULTIAGENT_ENVS:
    env = parallel_env(task, n_agents=2)
    env.reset(seed=0)
    for _ in range(5):
        env.step({a: env.action_space(a).sample() for a in env.agents})
    env.close()
    print("made", task)
"""


@pytest.mark.timeout(1200)  # the install and every task on a busy 2-core machine
def test_installed_wheel_works_from_another_folder(venv: Path, tmp_path: Path) -> None:
    """From a folder with no checkout in sight: every task, a short training run, a bundled
    study (by its path as the docs write it), the help text."""
    env, bin_ = _clean_env(), venv / "bin"
    work = tmp_path / "elsewhere"
    work.mkdir()

    def run(*cmd: str, timeout: float = 300) -> str:
        done = subprocess.run(
            cmd, cwd=work, env=env, capture_output=True, text=True, timeout=timeout
        )
        assert done.returncode == 0, f"{cmd}:\n{done.stdout}\n{done.stderr}"
        return done.stdout

    out = run(str(bin_ / "python"), "-c", USE)
    made = [line.removeprefix("made ") for line in out.splitlines() if line.startswith("made ")]
    from sumo_rl_drive.envs import ENVS
    from sumo_rl_drive.multiagent import MULTIAGENT_ENVS

    assert made == [*ENVS, *MULTIAGENT_ENVS]

    run(
        str(bin_ / "sumo-rl-drive"), "train", "--steps", "300", "--eval-every", "300",
        "--eval-episodes", "1", "--set", "learning_starts=100", "--set", "batch_size=16",
        "--no-baseline", "--no-progress", "--out", "runs",
    )  # fmt: skip
    run_dir = work / "runs" / "LaneKeeping-v0" / "sac" / "seed0"
    assert (run_dir / "model.zip").is_file() and (run_dir / "result.json").is_file()

    listed = run(str(bin_ / "sumo-rl-drive"), "study", "train/studies/smoke.yaml", "--dry-run")
    assert "LaneKeepingPixels-v0" in listed

    assert "usage: sumo-rl-drive" in run(str(bin_ / "sumo-rl-drive"), "--help")
