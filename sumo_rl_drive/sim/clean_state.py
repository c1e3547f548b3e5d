"""A clean simulation state without a reload: the state SUMO had right after a reload, kept in
a file and restored with ``loadState`` (0.7-1.8 ms instead of a 6.5-9 ms reload).

What it restores and what not (measured with SUMO 1.28.0, see docs/simulation.md): time 0 and
no vehicles, yes; SUMO's random state, no (a state of a fresh generator stores a draw count,
and loading it advances the current generator); internal state SUMO does not save, only once
every vehicle, pending ones too, was removed and SUMO stepped once to let go of what they held.
So the engine uses it for episodes in which nothing draws from SUMO's random state and no
vehicle is pending: those without background traffic.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any


class CleanState:
    """The state file of one engine (in a temporary folder removed by :meth:`close`)."""

    def __init__(self) -> None:
        self._dir: tempfile.TemporaryDirectory[str] | None = None
        self.path = ""  # the state file ("" until saved)

    @property
    def saved(self) -> bool:
        return bool(self.path)

    def save(self, api: Any) -> None:
        """Keep the state of ``api``'s simulation now (call right after a reload)."""
        if self._dir is None:
            self._dir = tempfile.TemporaryDirectory(prefix="sumo-rl-drive-")
        path = str(Path(self._dir.name) / "clean.xml")
        api.simulation.saveState(path)
        self.path = path

    def restore(self, api: Any) -> None:
        """Remove every vehicle (pending ones too) with its context subscription, step once,
        and load the saved state."""
        veh = api.vehicle
        for vid in (*veh.getIDList(), *api.simulation.getPendingVehicles()):
            veh.unsubscribeContext(vid, api.constants.CMD_GET_VEHICLE_VARIABLE, 0.0)
            veh.remove(vid)
        api.simulationStep()
        api.simulation.loadState(self.path)

    def close(self) -> None:
        if self._dir is not None:
            self._dir.cleanup()
            self._dir, self.path = None, ""
