"""The data the package carries, found through :mod:`importlib.resources` wherever it is installed.

``sumo_rl_drive/data/`` holds four folders: ``scenarios`` (one scenario file per task),
``networks`` (the bundled road networks, built ``.net.xml`` and their plain-XML sources),
``train`` (the hyperparameter files and ``studies/``) and ``models`` (the shipped trained
policies, one folder per task). In a checkout they are symlinks to the top-level
``scenarios/``, ``networks/``, ``train/`` and ``models/`` where the files are written; a wheel
(and so every non-editable install and the Docker image) holds copies of them. See
docs/packaging.md.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Literal

from sumo_rl_drive.errors import SumoRlDriveError

DataFolder = Literal["scenarios", "networks", "train", "models"]
DATA_FOLDERS: tuple[DataFolder, ...] = ("scenarios", "networks", "train", "models")
"""The folders under ``sumo_rl_drive/data/`` (each mirrors the top-level folder of that name)."""


class PackageDataError(SumoRlDriveError, FileNotFoundError):
    """A folder of the package's data is missing (a broken install, or a checkout whose
    symlinks were not kept)."""


def data_dir(name: DataFolder) -> Path:
    """The folder ``sumo_rl_drive/data/<name>`` of the imported package, as a real path.

    In a checkout the symlink is resolved, so the path (and any message naming a file in it) is
    the top-level folder that users edit.

    Raises:
        PackageDataError: the folder is not there or the package is not on a file system.
    """
    if name not in DATA_FOLDERS:
        raise PackageDataError(f"unknown data folder {name!r}; known: {', '.join(DATA_FOLDERS)}")
    folder = resources.files("sumo_rl_drive").joinpath("data", name)
    if not isinstance(folder, Path) or not folder.is_dir():
        raise PackageDataError(
            f"the package's {name} folder is missing ({folder}): reinstall sumo-rl-drive, or in a "
            f"checkout restore the symlink sumo_rl_drive/data/{name} -> ../../{name} "
            "(git config core.symlinks true)"
        )
    return folder.resolve()


__all__ = ["DATA_FOLDERS", "DataFolder", "PackageDataError", "data_dir"]
