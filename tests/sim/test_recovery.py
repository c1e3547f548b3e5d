"""A lost simulation worker costs the learner nothing: killed (SIGKILL), crashed (SIGSEGV) or
stopped (SIGSTOP) mid-episode or during a reset, it is replaced, the episode is replayed, and
the observations go on exactly as in an undisturbed run; a replay that cannot match ends the
episode truncated, and the next reset works. Real SUMO workers, real signals."""

from __future__ import annotations

import os
import shutil
import signal
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import sumo_rl_drive  # noqa: F401  (registers the envs)
from sumo_rl_drive.baselines import make_baseline
from sumo_rl_drive.sim import resolve_network

PIXELS = "AdaptiveCombinedControlPixels-v0"  # pixels, 3 stacked frames, a front vehicle
NAVA = "AdaptiveNavigation-v0"  # pixels, 3 stacked frames, SUMO traffic on the whole map
TIMEOUT = 2.0  # [s] worker timeout of these tests (the default is 10 s)


def _bytes(obs: Any) -> bytes:
    if isinstance(obs, dict):
        return b"".join(np.ascontiguousarray(obs[k]).tobytes() for k in sorted(obs))
    return np.ascontiguousarray(obs).tobytes()


def _worker(env: gym.Env[Any, Any]) -> int:
    pid = env.unwrapped.session.worker_pid  # type: ignore[attr-defined]
    assert pid is not None
    return pid


Disturb = Callable[[gym.Env[Any, Any]], None]


def _signal(sig: signal.Signals) -> Disturb:
    return lambda env: os.kill(_worker(env), sig)


class Rollout:
    """An episode driven by the task's reference controller (deterministic), with
    disturbances before chosen steps; what the learner saw."""

    def __init__(
        self,
        task: str,
        steps: int,
        disturb: dict[int, Disturb] | None = None,
        seed: int = 3,
        **kwargs: Any,
    ) -> None:
        env = gym.make(
            f"sumo_rl_drive/{task}", sim_isolation="process", sim_timeout=TIMEOUT, **kwargs
        )
        baseline = make_baseline(task)
        self.env = env
        obs, info = env.reset(seed=seed)
        baseline.reset(env)
        self.obs, self.rewards, self.restarts = [_bytes(obs)], [0.0], [info["sim_restarts"]]
        self.pids = [_worker(env)]
        self.ended: dict[str, Any] | None = None
        self.step_seconds: list[float] = []
        for i in range(steps):
            if disturb and i in disturb:
                disturb[i](env)
            t = time.perf_counter()
            obs, reward, terminated, truncated, info = env.step(baseline.act(env))
            self.step_seconds.append(time.perf_counter() - t)
            self.obs.append(_bytes(obs))
            self.rewards.append(float(reward))
            self.restarts.append(info["sim_restarts"])
            self.pids.append(_worker(env))
            if terminated or truncated:
                self.ended = {"terminated": terminated, "truncated": truncated, **info}
                break

    def close(self) -> None:
        self.env.close()


@pytest.fixture(scope="module")
def undisturbed() -> Callable[[str, int], Rollout]:
    """One undisturbed rollout per (task, steps), shared by the tests of this module."""
    cache: dict[tuple[str, int], Rollout] = {}

    def get(task: str, steps: int) -> Rollout:
        if (task, steps) not in cache:
            run = Rollout(task, steps)
            run.close()
            assert run.ended is None, f"{task}: the reference episode ended early: {run.ended}"
            assert set(run.restarts) == {0}  # healthy steps never trip the timeout
            cache[task, steps] = run
        return cache[task, steps]

    return get


def _same(a: Rollout, b: Rollout) -> None:
    assert len(a.obs) == len(b.obs)
    for i, (x, y) in enumerate(zip(a.obs, b.obs, strict=True)):
        assert x == y, f"observation {i} differs"
    assert a.rewards == b.rewards


def test_sigkill_mid_episode_on_a_pixel_task(undisturbed: Callable[[str, int], Rollout]) -> None:
    run = Rollout(PIXELS, 120, {40: _signal(signal.SIGKILL)})
    run.close()
    _same(undisturbed(PIXELS, 120), run)
    assert run.restarts[40] == 0 and run.restarts[41:] == [1] * 80  # obs i follows step i-1
    assert run.pids[41] != run.pids[40]


def test_sigstop_mid_episode_on_a_pixel_task(undisturbed: Callable[[str, int], Rollout]) -> None:
    run = Rollout(PIXELS, 120, {60: _signal(signal.SIGSTOP)})
    run.close()
    _same(undisturbed(PIXELS, 120), run)
    assert run.restarts[-1] == 1
    # the stopped worker costs the timeout plus a restart, not 120 s
    assert TIMEOUT <= run.step_seconds[60] < TIMEOUT + 10.0


def test_repeated_losses_in_one_navigation_episode(
    undisturbed: Callable[[str, int], Rollout],
) -> None:
    losses = {
        20: _signal(signal.SIGKILL),
        21: _signal(signal.SIGKILL),  # the replacement, killed at once
        50: _signal(signal.SIGSEGV),  # a crash
        90: _signal(signal.SIGSTOP),  # a hang
    }
    run = Rollout(NAVA, 120, losses)
    run.close()
    _same(undisturbed(NAVA, 120), run)
    assert run.restarts[21] == 1 and run.restarts[22] == 2 and run.restarts[-1] == 4
    assert len(set(run.pids)) == 5


def _stop_then_kill(delay: float) -> Callable[[int], threading.Thread]:
    """SIGSTOP the worker now and SIGKILL it ``delay`` [s] later, from another thread (so the
    command sent meanwhile is in flight when the worker dies)."""

    def start(pid: int) -> threading.Thread:
        os.kill(pid, signal.SIGSTOP)
        t = threading.Timer(delay, os.kill, (pid, signal.SIGKILL))
        t.start()
        return t

    return start


@pytest.mark.parametrize(
    ("task", "how"),
    [
        (NAVA, "killed before"),  # found dead by the route query of the next episode
        (PIXELS, "killed while in flight"),  # begin_episode sent, the worker dies
        (PIXELS, "stopped"),  # begin_episode sent, no answer
        (NAVA, "stopped"),
    ],
)
def test_loss_during_reset(task: str, how: str) -> None:
    kw: dict[str, Any] = {"sim_isolation": "process", "sim_timeout": TIMEOUT}
    envs = [gym.make(f"sumo_rl_drive/{task}", **kw) for _ in range(2)]
    ref, env = envs
    drivers = [make_baseline(task) for _ in envs]
    try:
        for e, d in zip(envs, drivers, strict=True):
            e.reset(seed=1)
            d.reset(e)
            for _ in range(30):
                e.step(d.act(e))
        pid = _worker(env)
        timer = None
        if how == "killed before":
            os.kill(pid, signal.SIGKILL)
        elif how == "killed while in flight":
            timer = _stop_then_kill(0.3)(pid)
        else:
            os.kill(pid, signal.SIGSTOP)
        obs, info = env.reset(seed=2)
        if timer is not None:
            timer.join()
        ref_obs, ref_info = ref.reset(seed=2)
        assert _bytes(obs) == _bytes(ref_obs)
        assert info["sim_restarts"] == 1 and ref_info["sim_restarts"] == 0
        assert _worker(env) != pid
        for d, e in zip(drivers, envs, strict=True):
            d.reset(e)
        for _ in range(40):  # and the episode goes on as the undisturbed one
            b, a = (e.step(d.act(e)) for e, d in zip(envs, drivers, strict=True))  # ref, env
            assert _bytes(a[0]) == _bytes(b[0]) and a[1:4] == b[1:4]
            assert a[4]["sim_restarts"] == 1 and not (a[2] or a[3])
    finally:
        for e in envs:
            e.close()


def test_a_replay_that_cannot_match_ends_the_episode_truncated(tmp_path: Path) -> None:
    net = tmp_path / "rural.net.xml"
    shutil.copy(resolve_network("rural_junctions"), net)
    env = gym.make(
        f"sumo_rl_drive/{NAVA}", network=str(net), sim_isolation="process", sim_timeout=TIMEOUT
    )
    try:
        env.reset(seed=5)
        baseline = make_baseline(NAVA)
        baseline.reset(env)
        saw_traffic = False
        for _ in range(150):
            _, _, terminated, truncated, _ = env.step(baseline.act(env))
            assert not (terminated or truncated)
            saw_traffic |= len(env.unwrapped.state.scene.yaws) > 0  # type: ignore[attr-defined]
        assert saw_traffic  # the ego's reports depend on the traffic
        # the network changes under the run (speed limits): a new worker's traffic differs
        net.write_text(net.read_text().replace('speed="13.89"', 'speed="7.00"'))
        os.kill(_worker(env), signal.SIGKILL)
        obs, reward, terminated, truncated, info = env.step(baseline.act(env))
        assert truncated and not terminated and reward == 0.0
        assert "differs" in info["sim_lost"] and info["sim_restarts"] == 1
        assert obs is not None
        # the next reset works (on the network as it now is)
        obs, info = env.reset(seed=6)
        assert info["sim_restarts"] == 0 and "sim_lost" not in info
        for _ in range(20):
            out = env.step(np.array([0.3, 0.0]))
            assert out[4]["sim_restarts"] == 0
    finally:
        env.close()


def test_process_isolation_puts_even_the_first_env_in_a_worker() -> None:
    from sumo_rl_drive.sim.session import inprocess_slot_taken

    env = gym.make("sumo_rl_drive/LaneKeeping-v0", sim_isolation="process")
    try:
        env.reset(seed=0)
        session = env.unwrapped.session  # type: ignore[attr-defined]
        assert session.in_worker and not inprocess_slot_taken()
    finally:
        env.close()
    with pytest.raises(ValueError, match="sim_isolation"):
        gym.make("sumo_rl_drive/LaneKeeping-v0", sim_isolation="thread")
