"""Reading YAML settings files (scenarios, hyperparameters, studies) with errors that name the
file: a missing file, one that is not text (a binary file), not YAML, not a mapping, or a
mapping with a key given twice (YAML itself would silently keep the last)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml


class _UniqueKeyLoader(yaml.SafeLoader):
    """yaml.SafeLoader that refuses a mapping with the same key twice."""


def _unique_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> dict[Any, Any]:
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=True)
        line = key_node.start_mark.line + 1
        try:
            first = seen.get(key)
        except TypeError:  # an unhashable key: let the constructor say so
            continue
        seen[key] = line
        if first is not None:
            raise yaml.constructor.ConstructorError(
                None, None, f"key {key!r} appears twice (lines {first} and {line})",
                key_node.start_mark,
            )  # fmt: skip
    return loader.construct_mapping(node, deep=True)


_UniqueKeyLoader.add_constructor(
    yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG,
    _unique_mapping,
)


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
        ``error``: the file is not text, not YAML, not a mapping, or has a key twice (names
            the file).
    """
    if not path.is_file():
        raise (missing or error)(f"{kind} file not found: {path}")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise error(
            f"{path}: not a text file (byte {exc.start} is not UTF-8); a {kind} file is YAML"
        ) from None
    except OSError as exc:
        raise error(f"{path}: cannot read the {kind} file: {exc.strerror or exc}") from None
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)
    except yaml.YAMLError as exc:
        raise error(f"{path}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise error(f"{path}: expected a mapping of {content}, got {type(data).__name__}")
    return data
