"""The classical controllers drive every car of a multi-agent episode (one controller per
car, reading that car's state); the evaluation counts each car's episode."""

from __future__ import annotations

from sumo_rl_drive.experiments.multiagent_eval import evaluate_multiagent_baseline
from sumo_rl_drive.multiagent import parallel_env


def test_navigation_baselines_bring_cars_to_their_own_targets() -> None:
    env = parallel_env("MultiAgentAdaptiveNavigation-v0", n_agents=3)
    ev = evaluate_multiagent_baseline(env, seeds=[1000])
    targets = {tuple(round(v) for v in c.navigator.target_xy) for c in env.cars.values()}
    env.close()
    assert ev.episodes == 1 and ev.result.episodes == 3  # one episode of each car
    assert len(targets) == 3  # each car its own target
    assert ev.result.success_rate >= 2 / 3
    for e in ev.result.details:
        assert e.terminated == e.success or e.failed  # success ends a car's episode
        assert e.length < 3000 or e.truncated
