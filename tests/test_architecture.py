"""The layer order holds (``[tool.importlinter]`` in pyproject.toml, docs/architecture.md): a
module imports only from its own layer or below, the siblings of a layer marked independent
not from each other, no package's modules import one another in a cycle, and no module of the
package imports the package root (whose ``__init__`` imports the envs to register them).

The contracts are checked by import-linter on the real package, and shown to fail on a copy of
the package with one upward import or one cycle added."""

from __future__ import annotations

import ast
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import REPO

PACKAGE = REPO / "sumo_rl_drive"
LINT_IMPORTS = Path(sys.executable).with_name("lint-imports")


def _lint_imports(cwd: Path, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [str(LINT_IMPORTS), "--no-cache", str(cwd / "pyproject.toml")],
        cwd=cwd, env=env, capture_output=True, text=True, timeout=300,
    )  # fmt: skip


def test_the_import_contracts_hold() -> None:
    done = _lint_imports(REPO)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "layers KEPT" in done.stdout
    assert "no cycles between siblings KEPT" in done.stdout


def _copy_with(tmp_path: Path, module: str, line: str) -> Path:
    """A copy of the package (modules and pyproject.toml only) with ``line`` added to
    ``module`` (a path under sumo_rl_drive/)."""
    shutil.copytree(
        PACKAGE, tmp_path / "sumo_rl_drive", symlinks=True,
        ignore=shutil.ignore_patterns("__pycache__", "data"),
    )  # fmt: skip
    shutil.copy2(REPO / "pyproject.toml", tmp_path / "pyproject.toml")
    target = tmp_path / "sumo_rl_drive" / module
    target.write_text(target.read_text() + f"\n{line}\n")
    return tmp_path


def _env_for(copy: Path) -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(copy)}  # the copy before the editable install


@pytest.mark.parametrize(
    ("module", "line", "broken", "says"),
    [
        (
            "sim/seeding.py", "import sumo_rl_drive.experiments.run  # noqa", "layers",
            "sumo_rl_drive.sim is not allowed to import sumo_rl_drive.experiments",
        ),
        (
            "baselines/speed.py", "import sumo_rl_drive.multiagent  # noqa", "layers",
            "sumo_rl_drive.baselines is not allowed to import sumo_rl_drive.multiagent",
        ),
        (
            "sim/seeding.py", "import sumo_rl_drive.sim.session  # noqa",
            "no cycles between siblings", "No cycles are allowed in sumo_rl_drive.sim.",
        ),
    ],
    ids=["upward", "independent-siblings", "cycle"],
)  # fmt: skip
def test_a_forbidden_import_breaks_a_contract(
    tmp_path: Path, module: str, line: str, broken: str, says: str
) -> None:
    copy = _copy_with(tmp_path, module, line)
    done = _lint_imports(copy, _env_for(copy))
    assert done.returncode != 0, done.stdout
    assert f"{broken} BROKEN" in done.stdout
    assert says in done.stdout


def _imports_of_root(path: Path) -> list[str]:
    """``import sumo_rl_drive`` / ``from sumo_rl_drive import X`` (X not a submodule) in a file."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found += [f"l.{node.lineno}" for a in node.names if a.name == "sumo_rl_drive"]
        elif isinstance(node, ast.ImportFrom) and node.module == "sumo_rl_drive":
            for alias in node.names:
                sub = PACKAGE / alias.name
                if not (sub.is_dir() or sub.with_suffix(".py").is_file()):
                    found.append(f"l.{node.lineno}: {alias.name}")
    return found


def test_no_module_imports_the_package_root() -> None:
    """The root's ``__init__`` imports the envs: a module below them that imported the root
    would import upward; importing any submodule runs it anyway (the tasks are registered)."""
    offenders = {
        str(path.relative_to(REPO)): found
        for path in sorted(PACKAGE.rglob("*.py"))
        if "data" not in path.relative_to(PACKAGE).parts and path != PACKAGE / "__init__.py"
        if (found := _imports_of_root(path))
    }
    assert offenders == {}


def test_the_package_root_holds_only_its_init_and_the_error_root() -> None:
    loose = sorted(p.name for p in PACKAGE.glob("*.py"))
    assert loose == ["__init__.py", "errors.py"]
