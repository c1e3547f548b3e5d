"""What every benchmark shares, written once: rows, medians, interleaved rounds, the JSON file,
the tables and the warm-up.

- :class:`Row`: the base of every row type, a frozen dataclass; :meth:`Row.as_dict` gives its
  fields and, after them, the derived figures (ratios, rates) that the row names in
  ``DERIVED``.
- :func:`median`, :func:`median_row`, :func:`ratios`: the median over rounds (of a figure, or
  the real round whose figure is the median) and round-by-round ratios to a baseline measured
  in the same round.
- :func:`interleaved`: configurations measured in interleaved rounds (each configuration once
  per round, in the same order every round), so that a slow spell of the machine hits them
  alike.
- :class:`Report`: the one JSON envelope of every benchmark (see there).
- :class:`Column`, :func:`table`: a rich table from rows and column specs.
- :data:`WARMUP_STEPS`, :func:`warm_up`: the untimed steps before a throughput measurement.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import platform
import statistics
from collections.abc import Callable, Hashable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any, ClassVar, TypeVar

from rich.console import JustifyMethod
from rich.table import Table
from rich.text import Text

from sumo_rl_drive.common.waiting import usable_cores
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.experiments.provenance import cpu_model, installed_version

__all__ = [
    "PACKAGES",
    "WARMUP_STEPS",
    "Column",
    "Report",
    "Row",
    "check_rounds",
    "interleaved",
    "machine_info",
    "median",
    "median_row",
    "ratios",
    "table",
    "warm_up",
]

WARMUP_STEPS = 50
"""Untimed steps before every env throughput measurement (ours and the peers'): first-call
costs such as loading the compiled dynamics from numba's cache or rasterising a map stay out."""


def warm_up(env: Any, seed: int) -> None:
    """:data:`WARMUP_STEPS` untimed random steps (resetting as episodes end)."""
    env.reset(seed=seed)
    for _ in range(WARMUP_STEPS):
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        if term or trunc:
            env.reset()


@dataclass(frozen=True)
class Row:
    """The base of every benchmark's row: a frozen dataclass whose :meth:`as_dict` is its
    fields followed by the derived figures named in ``DERIVED`` (properties of the row)."""

    DERIVED: ClassVar[tuple[str, ...]] = ()
    """the properties (ratios, rates) that :meth:`as_dict` adds after the fields"""

    def as_dict(self) -> dict[str, Any]:
        """The row as a JSON-ready dict: the fields, then the derived figures."""
        d = dataclasses.asdict(self)
        d.update((name, getattr(self, name)) for name in self.DERIVED)
        return d


_R = TypeVar("_R")
_K = TypeVar("_K", bound=Hashable)
_T = TypeVar("_T")


def median(values: Iterable[float]) -> float:
    """The median over the rounds (``statistics.median``: the mean of the two middle values for
    an even count); NaN when there are none."""
    data = list(values)
    return statistics.median(data) if data else math.nan


def median_row(rows: Sequence[_R], key: Callable[[_R], float], *, high: bool = False) -> _R:
    """The row (a real round, not a mix of rounds) whose ``key`` is the median: for an even
    count the lower middle one, or with ``high`` the upper one (as ``statistics.median_low``
    and ``median_high`` choose)."""
    if not rows:
        raise ConfigError("median_row: no rows")
    ordered = sorted(rows, key=key)
    return ordered[len(ordered) // 2 if high else (len(ordered) - 1) // 2]


def ratios(values: Sequence[float], baselines: Sequence[float]) -> list[float]:
    """Round by round, ``values[r] / baselines[r]``: each against the baseline measured in the
    same round."""
    return [v / b for v, b in zip(values, baselines, strict=True)]


def check_rounds(rounds: int) -> None:
    """Refuse fewer than one round (a :class:`~sumo_rl_drive.errors.ConfigError`)."""
    if rounds < 1:
        raise ConfigError(f"rounds must be >= 1, got {rounds}")


def interleaved(
    plan: Sequence[_K], rounds: int, measure: Callable[[_K, int], _T]
) -> dict[_K, list[_T]]:
    """``measure(configuration, round)`` for every configuration of ``plan``, once per round,
    in ``plan``'s order, ``rounds`` times (round 0 first); per configuration, its results in
    round order."""
    check_rounds(rounds)
    samples: dict[_K, list[_T]] = {k: [] for k in plan}
    for r in range(rounds):
        for k in plan:
            samples[k].append(measure(k, r))
    return samples


PACKAGES = (
    "sumo-rl-drive",
    "eclipse-sumo",
    "libsumo",
    "numpy",
    "numba",
    "opencv-python-headless",
    "gymnasium",
    "pettingzoo",
    "stable-baselines3",
    "sb3-contrib",
    "torch",
    "highway-env",
)
"""The packages whose versions a benchmark file records (None: not installed)."""


def machine_info() -> dict[str, Any]:
    """The machine now: CPU model, cores (all, and those this process may use), load average
    (1, 5 and 15 minutes), Python, the platform and :data:`PACKAGES`' versions."""
    return {
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "usable_cores": usable_cores(),
        "load_average": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
        "python": platform.python_version(),
        "platform": platform.platform(),
        "packages": {p: installed_version(p) for p in PACKAGES},
    }


def _now() -> str:
    return datetime.now(UTC).isoformat(timespec="seconds")


ENVELOPE = ("benchmark", "started", "finished", "machine", "settings", "sections")
"""The keys every benchmark file has, besides its sections."""


@dataclass
class Report:
    """One benchmark run, as its JSON file: the same envelope for every benchmark.

    ``{"benchmark": its name, "started": ..., "finished": ... (UTC, ISO 8601), "machine":
    machine_info() at the start, "settings": the arguments, "sections": [the names of the
    sections, in order], <section>: [row dicts], ...}``: each section is a list of rows
    (``Row.as_dict()``) named by what they hold (``"vec"``, ``"sim"``, ``"peers"``, ...); a
    benchmark writes one or a few (``sumo-rl-drive bench`` alone: envs, peers, sim, render).
    """

    benchmark: str
    settings: dict[str, Any]
    machine: dict[str, Any] = field(default_factory=machine_info)
    started: str = field(default_factory=_now)
    sections: dict[str, list[dict[str, Any]]] = field(default_factory=dict)
    finished: str | None = None

    def add(self, name: str, rows: Iterable[Row | Mapping[str, Any]]) -> None:
        """Add (or extend) the section ``name`` with ``rows`` (rows or ready dicts)."""
        if name in ENVELOPE:
            raise ConfigError(f"a section cannot be named {name!r}: the envelope uses it")
        self.sections.setdefault(name, []).extend(
            r.as_dict() if isinstance(r, Row) else dict(r) for r in rows
        )

    def as_dict(self) -> dict[str, Any]:
        """The JSON document: the envelope, then the sections."""
        return {
            "benchmark": self.benchmark,
            "started": self.started,
            "finished": self.finished,
            "machine": self.machine,
            "settings": self.settings,
            "sections": list(self.sections),
            **self.sections,
        }

    def write(self, path: str | Path) -> Path:
        """Write the file (``finished`` set to now) and return its path."""
        self.finished = _now()
        out = Path(path)
        out.write_text(json.dumps(self.as_dict(), indent=2))
        return out

    @classmethod
    def read(cls, path: str | Path) -> Report:
        """A file written by :meth:`write` (a :class:`~sumo_rl_drive.errors.ConfigError` for a
        file without the envelope)."""
        doc = json.loads(Path(path).read_text())
        if not isinstance(doc, dict) or any(k not in doc for k in ENVELOPE):
            raise ConfigError(f"{path}: not a benchmark file (keys {', '.join(ENVELOPE)})")
        return cls(
            benchmark=doc["benchmark"],
            settings=doc["settings"],
            machine=doc["machine"],
            started=doc["started"],
            sections={name: doc[name] for name in doc["sections"]},
            finished=doc["finished"],
        )


@dataclass(frozen=True)
class Column:
    """One column of a table: its header, where the cell comes from (a row attribute, a field
    or a derived property, or a function of the row) and the format of a number."""

    header: str
    value: str | Callable[[Any], object]
    fmt: str = ""
    """a format spec for numbers (``",.0f"``); text is shown as it is"""
    justify: JustifyMethod = "right"

    def cell(self, row: Any) -> str:
        """The text of this column's cell for ``row``."""
        v = getattr(row, self.value) if isinstance(self.value, str) else self.value(row)
        return v if isinstance(v, str) else format(v, self.fmt)


def table(title: str, columns: Sequence[Column], rows: Iterable[Any]) -> Table:
    """A rich table: one line per row, one cell per column."""
    t = Table(title=title)
    for c in columns:
        t.add_column(c.header, justify=c.justify)
    for row in rows:
        t.add_row(*(Text(c.cell(row)) for c in columns))
    return t
