"""Each task id is written once: only ``envs.ENVS`` (and ``multiagent.MULTIAGENT_ENVS``) list
them; every other list of tasks in the package derives from those tables."""

from __future__ import annotations

import ast
from pathlib import Path

import sumo_rl_drive
from sumo_rl_drive.baselines import BASELINES
from sumo_rl_drive.cli import build_parser
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS, SINGLE_AGENT_TASK

PACKAGE = Path(sumo_rl_drive.__file__).parent
IDS = set(ENVS) | set(MULTIAGENT_ENVS)
TABLES = {("envs/__init__.py", "ENVS"), ("multiagent/__init__.py", "MULTIAGENT_ENVS")}


def _ids_in(node: ast.AST) -> list[str]:
    items: list[ast.expr | None] = []
    if isinstance(node, ast.List | ast.Tuple | ast.Set):
        items = list(node.elts)
    elif isinstance(node, ast.Dict):
        items = list(node.keys) + list(node.values)
    return [i.value for i in items if isinstance(i, ast.Constant) and i.value in IDS]


def test_no_collection_in_the_package_spells_two_task_ids() -> None:
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE).as_posix()
        if rel.startswith("data/"):
            continue
        tree = ast.parse(path.read_text(), filename=rel)
        allowed = {
            id(n.value)
            for n in ast.walk(tree)
            if isinstance(n, ast.Assign | ast.AnnAssign)
            for t in ([n.target] if isinstance(n, ast.AnnAssign) else n.targets)
            if isinstance(t, ast.Name) and (rel, t.id) in TABLES
        }
        for node in ast.walk(tree):
            if id(node) not in allowed and len(_ids_in(node)) >= 2:
                found.append(f"{rel}:{node.lineno}: {_ids_in(node)}")  # type: ignore[attr-defined]
    assert found == [], "\n".join(found)


def test_the_derived_lists_follow_the_table() -> None:
    assert list(BASELINES) == list(ENVS)
    bench = build_parser().parse_args(["bench"])
    assert bench.tasks == list(ENVS)
    assert bench.multiagent_tasks == list(MULTIAGENT_ENVS)
    assert list(SINGLE_AGENT_TASK) == list(MULTIAGENT_ENVS)
    assert set(SINGLE_AGENT_TASK.values()) <= set(ENVS)
