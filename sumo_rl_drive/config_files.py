"""Reading YAML settings files (scenarios, hyperparameters) with errors that name the file."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml


def read_mapping(
    path: Path,
    error: type[Exception],
    kind: str,
    content: str,
    missing: type[Exception] | None = None,
) -> dict[str, Any]:
    """The mapping a YAML file holds (a ``kind`` file of ``content``).

    Raises:
        ``missing`` (default ``error``): the file does not exist (names the path).
        ``error``: the file is not YAML or not a mapping (names the file).
    """
    if not path.is_file():
        raise (missing or error)(f"{kind} file not found: {path}")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise error(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise error(f"{path}: expected a mapping of {content}, got {type(data).__name__}")
    return data
