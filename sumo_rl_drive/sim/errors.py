"""Errors raised by the simulation layer; each message names the file or id at fault."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from sumo_rl_drive.sim.netfile import NetworkFileError


class SumoSessionError(RuntimeError):
    """The SUMO session cannot be started or used as asked."""


class UnknownIdError(KeyError, ValueError):
    """An edge, lane or vehicle id that the loaded network or simulation does not have."""

    def __init__(self, kind: str, ident: str, known: Iterable[str], where: str = "") -> None:
        close = difflib.get_close_matches(ident, list(known), n=3)
        hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
        place = f" in {where}" if where else ""
        self.message = f"unknown {kind} {ident!r}{place}{hint}"
        super().__init__(self.message)

    def __reduce__(self) -> tuple[type, tuple[str, str, tuple[str, ...], str]]:
        # picklable (errors cross the worker-process pipe): rebuild from the message alone
        return (_PlainUnknownIdError, (self.message,))  # type: ignore[return-value]

    def __str__(self) -> str:
        return self.message


class _PlainUnknownIdError(UnknownIdError):
    def __init__(self, message: str) -> None:
        self.message = message
        KeyError.__init__(self, message)


class RouteNotFoundError(ValueError):
    """No route connects the two edges."""


class WorkerError(RuntimeError):
    """The simulation worker process failed, hung or died."""


__all__ = [
    "NetworkFileError",
    "RouteNotFoundError",
    "SumoSessionError",
    "UnknownIdError",
    "WorkerError",
]
