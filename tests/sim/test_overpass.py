"""At the overpass, vehicles on one level are not neighbours of those on the other."""

from __future__ import annotations

import numpy as np

from sumo_rl_drive.sim import SumoSession


def _crossing_positions(s: SumoSession) -> tuple[float, float]:
    """Positions on lane 1 of the bridge and of the underpass where the two cross [m]."""
    topo = s.engine.get_topology()
    samples = []
    for edge in ("bridge", "underpass"):
        pos = np.linspace(0, topo.edges[edge].length, 600)
        xy = np.array([s.call("simulation", "convert2D", edge, float(p), 1) for p in pos])
        samples.append((pos, xy))
    (pb, b), (pu, u) = samples
    d = np.linalg.norm(b[:, None, :] - u[None, :, :], axis=2)
    i, j = np.unravel_index(np.argmin(d), d.shape)
    return float(pb[i]), float(pu[j])


def test_levels_are_not_neighbours() -> None:
    with SumoSession("highway_eight", seed=0) as s:
        e = s.engine
        pb, pu = _crossing_positions(s)
        e.add_vehicle("upper", ["bridge"], lane=1, pos=pb + 2.0)
        e.add_vehicle("upper_follower", ["bridge"], lane=1, pos=pb - 15.0)
        e.add_vehicle("lower", ["underpass"], lane=1, pos=pu + 2.0)
        for vid in ("upper", "upper_follower", "lower"):
            s.call("vehicle", "setSpeedMode", vid, 0)
            s.call("vehicle", "setSpeed", vid, 0.0)
        e.step()
        (ux, uy, uz) = s.call("vehicle", "getPosition3D", "upper")
        (lx, ly, lz) = s.call("vehicle", "getPosition3D", "lower")
        assert np.hypot(ux - lx, uy - ly) < 6.0  # one above the other in plan view
        assert uz - lz >= 5.0
        upper = e.nearby("upper", 50.0)
        assert "lower" not in upper.ids and "lower" in upper.other_level
        assert "upper_follower" in upper.ids
        lower = e.nearby("lower", 50.0)
        assert "upper" not in lower.ids and "upper_follower" not in lower.ids
        # SUMO itself sees no collision between the levels
        report = e.step()
        assert not report.collisions
