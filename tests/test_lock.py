"""The install is locked: the venv that runs these tests holds exactly ``requirements.lock``
(every distribution by name and version, pip and setuptools included; the project itself
aside), the lock satisfies every range of ``pyproject.toml`` (all extras) and every deliberate
pin of ``constraints.txt``. A stale venv (an older or newer package than the lock, one the lock
does not name, one it lacks) fails here, so CI cannot pass on a venv the lock would not make.
"""

from __future__ import annotations

import importlib.metadata
import sysconfig
import tomllib
from pathlib import Path

import pytest
from packaging.markers import Marker
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

from tests.helpers.lock import PROJECT, REPO, locked_versions


def installed_versions() -> dict[str, str]:
    """What the venv's site-packages hold, by canonical name, the project aside. Only the
    site-packages folders are read, not all of ``sys.path``: Ray puts its vendored copies
    (``ray/thirdparty_files``, colorama among them) on ``sys.path`` once it is imported."""
    site = sorted({sysconfig.get_path("purelib"), sysconfig.get_path("platlib")})
    found = {
        canonicalize_name(dist.metadata["Name"]): dist.version
        for dist in importlib.metadata.distributions(path=site)
    }
    found.pop(PROJECT, None)
    return found


def _pyproject_requirements() -> list[Requirement]:
    project = tomllib.loads((REPO / "pyproject.toml").read_text())["project"]
    texts = list(project["dependencies"])
    for extra in project["optional-dependencies"].values():
        texts.extend(extra)
    return [Requirement(text) for text in texts]


def test_the_venv_holds_exactly_the_lock() -> None:
    pins, have = locked_versions(), installed_versions()
    missing = sorted(set(pins) - set(have))
    unlocked = sorted(f"{name}=={have[name]}" for name in set(have) - set(pins))
    differ = sorted(
        f"{name}: {have[name]} installed, {pins[name]} locked"
        for name in set(pins) & set(have)
        if Version(have[name]) != Version(pins[name])
    )
    assert (missing, unlocked, differ) == ([], [], []), (
        "the venv is not the lock's (run `make setup`; remove .venv/.setup-stamp first when "
        f"the venv was changed by hand): missing {missing}, not locked {unlocked}, "
        f"other versions {differ}"
    )


def test_the_lock_meets_every_range_of_pyproject() -> None:
    """pyproject.toml changed without `make lock` fails here, naming the requirement."""
    pins = locked_versions()
    unmet = []
    for req in _pyproject_requirements():
        if req.marker is not None and not Marker(str(req.marker)).evaluate({"extra": ""}):
            continue
        version = pins.get(canonicalize_name(req.name))
        if version is None or not req.specifier.contains(version, prereleases=True):
            unmet.append(f"{req} (locked: {version})")
    assert unmet == [], f"requirements.lock does not meet pyproject.toml (run `make lock`): {unmet}"


def test_the_lock_holds_the_deliberate_pins() -> None:
    pins = locked_versions()
    lines = (REPO / "constraints.txt").read_text().splitlines()
    reqs = [Requirement(line) for line in lines if line.strip() and not line.startswith("#")]
    assert reqs, "constraints.txt holds no pin"
    unmet = [
        f"{req} (locked: {pins.get(canonicalize_name(req.name))})"
        for req in reqs
        if not req.specifier.contains(pins.get(canonicalize_name(req.name), "0"))
    ]
    assert unmet == []
    # torch's CPU build, not the default index's CUDA one
    assert pins["torch"] == "2.13.0+cpu"


def test_locked_versions_reads_pins_and_refuses_other_lines(tmp_path: Path) -> None:
    lock = tmp_path / "requirements.lock"
    lock.write_text("# header\nNumPy==2.4.6\n    # via gymnasium\nrich_text==1.0  # note\n")
    assert locked_versions(lock) == {"numpy": "2.4.6", "rich-text": "1.0"}
    lock.write_text("numpy>=2\n")
    with pytest.raises(AssertionError, match="requirements.lock:1: not a pin: numpy>=2"):
        locked_versions(lock)
