"""SoloEngine: a car without a SUMO twin asks SUMO nothing after its first episode began
(no round trip to a worker per reset or reroute), with the same episodes as in this process."""

from __future__ import annotations

from collections import Counter
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.envs.solo import SoloEngine
from sumo_rl_drive.sim import worker as worker_module
from sumo_rl_drive.sim.errors import RouteNotFoundError, UnknownIdError


def _bytes(obs: Any) -> bytes:
    if isinstance(obs, dict):
        return b"".join(np.asarray(obs[k]).tobytes() for k in sorted(obs))
    return np.asarray(obs).tobytes()


def _rollout(env: Any, steps: int, seed: int) -> list[bytes]:
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    out = [_bytes(obs)]
    for _ in range(steps):
        action = rng.uniform(env.action_space.low, env.action_space.high)
        obs, reward, terminated, truncated, info = env.step(action.astype(np.float32))
        out.append(_bytes(obs) + repr((reward, sorted(info.items()))).encode())
        if terminated or truncated:
            obs, _ = env.reset()
            out.append(_bytes(obs))
    return out


@pytest.mark.parametrize("task", ["LaneKeeping-v0", "Navigation-v0"])
def test_a_solo_env_in_a_worker_sends_nothing_after_its_first_reset(
    task: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    sent: Counter[str] = Counter()
    request = worker_module.EngineWorker.request

    def counting(self: Any, name: str, args: tuple[Any, ...], timeout: float) -> Any:
        sent[name] += 1
        return request(self, name, args, timeout)

    monkeypatch.setattr(worker_module.EngineWorker, "request", counting)
    remote = gym.make(f"sumo_rl_drive/{task}", sim_isolation="process")
    try:
        remote.reset(seed=3)
        assert sent["begin_episode"] == 1
        sent.clear()
        episodes = _rollout(remote, 400, seed=4)
        routes = sent.pop("route", 0)
        assert sent == Counter(), "only route queries (each pair once) after the first episode"
        if task == "Navigation-v0":
            assert routes > 0  # the navigator planned routes, through the cache
    finally:
        remote.close()
    here = gym.make(f"sumo_rl_drive/{task}", sim_isolation="inprocess")
    try:
        here.reset(seed=3)
        assert _rollout(here, 400, seed=4) == episodes
    finally:
        here.close()


def test_routes_are_asked_once_per_pair_and_a_refusal_is_kept() -> None:
    env = gym.make("sumo_rl_drive/Navigation-v0", sim_isolation="inprocess")
    try:
        env.reset(seed=0)
        engine = env.unwrapped.session.engine
        solo = SoloEngine(engine)
        edges = sorted(env.unwrapped.navigator.topo.edges)
        asked: Counter[tuple[str, str]] = Counter()

        class Counting:
            def route(self, a: str, b: str) -> Any:
                asked[a, b] += 1
                return engine.route(a, b)

        solo.engine = Counting()  # type: ignore[assignment]
        pairs = [(a, b) for a in edges[:3] for b in edges[-3:]]

        def ask_all() -> list[Any]:
            out: list[Any] = []
            for a, b in pairs:
                try:
                    out.append(solo.route(a, b))
                except RouteNotFoundError as exc:
                    out.append(exc)
            return out

        first = ask_all()
        assert ask_all() == first  # the same routes, the same refusals
        assert set(asked.values()) == {1}
        assert len(asked) == len(pairs)
        for _ in range(2):
            with pytest.raises(UnknownIdError, match="no such edge"):
                solo.route("no such edge", edges[0])
        assert asked["no such edge", edges[0]] == 1
    finally:
        env.close()
