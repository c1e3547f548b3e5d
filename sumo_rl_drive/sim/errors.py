"""Errors raised by the simulation layer; each message names the file or id at fault."""

from __future__ import annotations

import difflib
from collections.abc import Iterable

from sumo_rl_drive.errors import SumoRlDriveError
from sumo_rl_drive.sim.netfile import NetworkFileError


class SumoSessionError(SumoRlDriveError, RuntimeError):
    """The SUMO session cannot be started or used as asked."""


class UnknownIdError(SumoRlDriveError, KeyError, ValueError):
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


class RouteNotFoundError(SumoRlDriveError, ValueError):
    """No route connects the two edges."""


class WorkerError(SumoRlDriveError, RuntimeError):
    """The simulation worker process failed, hung or died."""


class WorkerLostError(WorkerError):
    """The simulation worker died (killed, crashed, a SUMO fatal error) or stopped answering
    within its timeout; a session in a worker recovers from it by itself."""


class RecoveryError(WorkerError):
    """A lost simulation could not be rebuilt: the replayed episode differs from what was
    reported, or no new worker could be started. The episode is over; reset to go on."""


class SumoCommandError(SumoRlDriveError, RuntimeError):
    """SUMO refused a command (a libsumo ``TraCIException``): the command and SUMO's message.

    Distinct from :class:`WorkerError`: the simulation is alive and answered, but said no.

    Args:
        command: the command SUMO refused, e.g. ``"vehicle.moveToXY('ego', ...)"``.
        message: SUMO's own message.
    """

    def __init__(self, command: str, message: str) -> None:
        self.command = command
        self.sumo_message = message
        super().__init__(f"SUMO refused {command}: {message}")

    def __reduce__(self) -> tuple[type, tuple[str, str]]:
        # picklable (errors cross the worker-process pipe)
        return (SumoCommandError, (self.command, self.sumo_message))


__all__ = [
    "NetworkFileError",
    "RecoveryError",
    "RouteNotFoundError",
    "SumoCommandError",
    "SumoSessionError",
    "UnknownIdError",
    "WorkerError",
    "WorkerLostError",
]
