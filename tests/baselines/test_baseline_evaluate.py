"""The baseline evaluation sorts episode ends by right of way and writes its figures."""

from __future__ import annotations

import json
from pathlib import Path

from sumo_rl_drive.baselines.evaluate import OUTCOMES, classify, main, run, summary


def test_classify_sorts_collisions_by_fault_and_speed() -> None:
    assert classify("none", 0.0, None, True, False) == "success"
    assert classify("vehicle", 0.0, "other", False, False) == "hit while standing"
    assert classify("vehicle", 0.0, "ego", False, False) == "our car's fault"  # stood where it
    assert classify("vehicle", 20.0, "ego", False, False) == "our car's fault"  # had to yield
    assert classify("vehicle", 20.0, "unclear", False, False) == "other collision"
    assert classify("off_road", 30.0, None, False, False) == "off road"
    assert classify("none", 30.0, None, False, False) == "off road"  # too far from the lane
    assert classify("none", 30.0, None, False, True) == "truncated"


def test_two_episodes_among_traffic(tmp_path: Path) -> None:
    """Two AdaptiveNavigation episodes: one outcome each, the same from the command."""
    episodes = run("AdaptiveNavigation-v0", [0, 1])
    assert [e.seed for e in episodes] == [0, 1]
    assert all(e.outcome in OUTCOMES and e.steps > 0 for e in episodes)
    s = summary(episodes)
    assert sum(s["counts"].values()) == 2
    out = tmp_path / "eval.json"
    assert main(["AdaptiveNavigation-v0", "--episodes", "1", "--json", str(out)]) == 0
    written = json.loads(out.read_text())
    assert written["episodes"][0]["seed"] == 0
    assert written["episodes"][0]["outcome"] == episodes[0].outcome
    assert written["episodes"][0]["steps"] == episodes[0].steps
