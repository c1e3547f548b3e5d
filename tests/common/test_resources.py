"""The package's data folders: found through importlib.resources, the top-level folders in a
checkout; the bundled studies by name from any folder. (The installed wheel: test_wheel.py.)"""

from __future__ import annotations

from pathlib import Path

import pytest

from sumo_rl_drive.common.resources import DATA_FOLDERS, PackageDataError, data_dir
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.scenario import scenario_path, scenarios_dir
from sumo_rl_drive.experiments.hyperparams import train_dir
from sumo_rl_drive.experiments.study import bundled_studies, load_study, study_path
from sumo_rl_drive.sim.netfile import BUNDLED_MAPS, networks_dir
from tests.helpers import REPO


def test_data_folders_are_the_top_level_ones_in_a_checkout() -> None:
    for name in DATA_FOLDERS:
        assert data_dir(name) == (REPO / name).resolve()
    assert scenarios_dir() == REPO / "scenarios"
    assert networks_dir() == REPO / "networks"
    assert train_dir() == REPO / "train"


def test_every_task_and_map_has_its_file() -> None:
    assert all(scenario_path(task).is_file() for task in ENVS)
    assert all((networks_dir() / m / f"{m}.net.xml").is_file() for m in BUNDLED_MAPS)


def test_unknown_data_folder_is_refused() -> None:
    with pytest.raises(PackageDataError, match="unknown data folder 'docs'"):
        data_dir("docs")  # type: ignore[arg-type]


def test_environment_variable_still_overrides(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.setenv("SUMO_RL_DRIVE_SCENARIOS", str(tmp_path))
    assert scenarios_dir() == tmp_path


def test_bundled_study_by_documented_path_or_name_from_any_folder(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.chdir(tmp_path)
    smoke = REPO / "train" / "studies" / "smoke.yaml"
    assert bundled_studies()["smoke"] == smoke
    for given in ("train/studies/smoke.yaml", "smoke", "smoke.yaml"):
        assert study_path(given) == smoke
    assert load_study("smoke").name == "smoke"
    # a file of that name in the working folder wins
    (tmp_path / "train" / "studies").mkdir(parents=True)
    own = tmp_path / "train" / "studies" / "smoke.yaml"
    own.write_text(smoke.read_text().replace("name: smoke", "name: mine"))
    assert load_study("train/studies/smoke.yaml").name == "mine"
    assert study_path("other/smoke.yaml") == Path("other/smoke.yaml")  # not a bundled path
