"""The multi-agent env's semantics on real simulations: cars that end leave SUMO while the
others go on, a crash between two learning cars is an ``ego`` collision for both, spawn
points apart, refusals that change nothing, and the same episodes in a worker process."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from sumo_rl_drive.envs.errors import InvalidActionError, ResetNeededError
from sumo_rl_drive.envs.scenario import load_scenario, scenario_path
from sumo_rl_drive.envs.spawn import SpawnError
from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.multiagent import parallel_env
from sumo_rl_drive.multiagent.driving import MultiAgentDrivingEnv
from sumo_rl_drive.sim.errors import SumoSessionError

ACC = "MultiAgentAdaptiveCombinedControl-v0"
NAV = "MultiAgentAdaptiveNavigation-v0"


def _one_lane_no_traffic() -> MultiAgentDrivingEnv:
    """ACC with every spawn point on bridge_1 (73.6 m apart) and no traffic: nothing but
    our three cars on the road."""
    cfg = load_scenario(scenario_path(ACC))
    cfg = cfg.model_copy(
        update={
            "spawn": cfg.spawn.model_copy(update={"lanes": "one"}),
            "traffic": cfg.traffic.model_copy(update={"density": 0.0}),
        }
    )
    return MultiAgentDrivingEnv(cfg, n_agents=3, sim_isolation="inprocess")


def test_a_rear_end_crash_of_two_cars_is_an_ego_collision_and_the_third_goes_on() -> None:
    env = _one_lane_no_traffic()
    _, first = env.reset(seed=0, options={"spawns": [0, 1, 10]})  # car_0 73.6 m behind car_1
    gap = 3534.19 / 48 - env.cars["car_1"].ego.params.length  # bumper to bumper [m]
    assert first["car_0"]["front_distance"] == pytest.approx(gap, abs=0.5)  # car_1 leads it
    assert first["car_1"]["front_distance"] == 100.0  # nothing ahead within 100 m
    ids = env.session.local_engine.vehicle_ids()
    assert {"car_0", "car_1", "car_2"} <= set(ids)
    # car_0 floors it straight ahead on the straight bridge, the others stand braking
    actions = {"car_0": np.array([1.0, 0.0], np.float32)}
    brake = np.array([-1.0, 0.0], np.float32)
    for _ in range(400):
        acts = {a: actions.get(a, brake) for a in env.agents}
        obs, rewards, terms, _truncs, infos = env.step(acts)
        if terms["car_0"]:
            break
    assert terms["car_0"] and terms["car_1"] and not terms["car_2"], infos
    assert infos["car_0"]["collision"] == "ego" and infos["car_0"]["collided_with"] == "car_1"
    assert infos["car_1"]["collision"] == "ego" and infos["car_1"]["collided_with"] == "car_0"
    assert rewards["car_0"] == -1.0 and rewards["car_1"] == -1.0
    assert env.agents == ["car_2"]
    left = set(env.session.local_engine.vehicle_ids())
    assert "car_0" not in left and "car_1" not in left and "car_2" in left
    for _ in range(20):  # the third car drives on alone
        obs, rewards, terms, _truncs, infos = env.step({"car_2": brake})
    assert set(obs) == {"car_2"} and not terms["car_2"]
    assert infos["car_2"]["collision"] == "none"
    env.close()


def test_spawns_are_distinct_and_apart_and_a_network_too_small_is_refused() -> None:
    env = parallel_env(ACC, n_agents=16)
    for seed in range(3):
        env.reset(seed=seed)
        xy = [c.ego.footprint() for c in env.live_cars]
        gaps = [math.hypot(a.x - b.x, a.y - b.y) for i, a in enumerate(xy) for b in xy[i + 1 :]]
        assert min(gaps) >= env.min_gap - 1.0  # centres vs the lane points: within a metre
        assert {c.ego.last_lane.rsplit("_", 1)[1] for c in env.live_cars} == {"0", "1", "2"}
    env.close()
    cfg = load_scenario(scenario_path(ACC))
    assert cfg.agents is not None
    cfg = cfg.model_copy(update={"agents": cfg.agents.model_copy(update={"min_gap": 500.0})})
    with pytest.raises(
        SpawnError, match=r"16 cars do not fit.*hold (\d+) cars at least 500 m"
    ) as e:
        MultiAgentDrivingEnv(cfg, n_agents=16)
    fits = int(re.search(r"hold (\d+) cars", str(e.value)).group(1))  # type: ignore[union-attr]
    assert 1 < fits < 16
    wide = MultiAgentDrivingEnv(cfg, n_agents=fits)  # as many as it says fit: they do
    wide.reset(seed=0)
    boxes = [c.ego.footprint() for c in wide.live_cars]
    assert all(
        math.hypot(a.x - b.x, a.y - b.y) >= 499.0
        for i, a in enumerate(boxes)
        for b in boxes[i + 1 :]
    )
    wide.close()
    with pytest.raises(ConfigError, match="n_agents=17: an integer from 1 to 16"):
        parallel_env(ACC, n_agents=17)


def test_refused_steps_change_nothing() -> None:
    env = parallel_env(ACC, n_agents=2, sim_isolation="inprocess")
    with pytest.raises(ResetNeededError):
        env.step({})
    _obs, _ = env.reset(seed=5)
    good = {a: np.array([0.5, 0.0], np.float32) for a in env.agents}
    with pytest.raises(ConfigError, match="missing car_1"):
        env.step({"car_0": good["car_0"]})
    with pytest.raises(ConfigError, match="not live: car_7"):
        env.step({**good, "car_7": good["car_0"]})
    with pytest.raises(InvalidActionError, match="car_1"):
        env.step({"car_0": good["car_0"], "car_1": np.array([3.0, 0.0], np.float32)})
    with pytest.raises(ConfigError, match="spawns"):
        env.reset(options={"spawns": [1, 1]})
    after, *_ = env.step(good)
    fresh = parallel_env(ACC, n_agents=2)  # in a worker: this process's libsumo is taken
    fresh.reset(seed=5)
    again, *_ = fresh.step(good)
    for a in env.possible_agents:
        assert np.array_equal(after[a], again[a])
    engine = env.session.local_engine
    with pytest.raises(SumoSessionError, match="no ego 'car_9'"):
        engine.remove_ego("car_9")
    env.close()
    fresh.close()


def test_the_same_episode_in_this_process_and_in_a_worker() -> None:
    def run(isolation: str) -> list[tuple[str, float, bool]]:
        env = parallel_env(NAV, n_agents=3, sim_isolation=isolation)
        env.reset(seed=11)
        rng = np.random.default_rng(0)
        out = []
        while env.agents and len(out) < 600:
            acts = {a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents}
            obs, rewards, terms, _truncs, _infos = env.step(acts)
            out += [(a, rewards[a], terms[a]) for a in sorted(rewards)]
            out += [(a, float(obs[a]["image"].sum()), False) for a in sorted(obs)]
        env.close()
        return out

    here = run("inprocess")
    assert any(t for _, _, t in here)  # cars ended and left during the run
    assert here == run("process")


def test_per_car_random_streams_are_named_by_car() -> None:
    env = parallel_env(ACC, n_agents=3)
    assert [c.stream_name("target") for c in env.cars.values()] == [
        "env.car_0.target",
        "env.car_1.target",
        "env.car_2.target",
    ]
    env.reset(seed=2)
    targets = {c.vid: c.state.target_speed for c in env.live_cars}
    assert len(set(targets.values())) == 3  # each car draws its own target velocity
    env.close()


def test_a_worker_killed_after_a_car_left_is_replaced_without_the_cars_noticing() -> None:
    import os
    import signal

    def run(kill: bool) -> list[tuple[str, float]]:
        env = parallel_env(NAV, n_agents=3, sim_isolation="process")
        env.reset(seed=11)
        rng = np.random.default_rng(0)
        out: list[tuple[str, float]] = []
        left = 0
        while env.agents and len(out) < 900:
            acts = {a: rng.uniform(-1, 1, 2).astype(np.float32) for a in env.agents}
            before = len(env.agents)
            obs, rewards, *_ = env.step(acts)
            out += [(a, rewards[a]) for a in sorted(rewards)]
            out += [(a, float(obs[a]["vector"].sum())) for a in sorted(obs)]
            if len(env.agents) < before:
                left += 1
                if kill and left == 1 and env.agents:  # remove_ego is in the journal now
                    os.kill(env.session.worker_pid, signal.SIGKILL)
        restarts = env.session.restarts
        env.close()
        assert left >= 1
        assert restarts == (1 if kill else 0)
        return out

    assert run(kill=True) == run(kill=False)


@pytest.mark.parametrize(("task", "network"), [(ACC, "long_straights"), (NAV, "highway_eight")])
def test_network_replaces_the_map(task: str, network: str) -> None:
    env = parallel_env(task, n_agents=4, network=network)
    assert env.net_path.name.startswith(network)
    obs, _ = env.reset(seed=0)
    assert set(obs) == set(env.possible_agents)
    lanes = {c.ego.last_lane for c in env.live_cars}
    assert all(lane in env.road.lanes for lane in lanes) and len(lanes) >= 2
    for _ in range(50):
        if not env.agents:
            break
        env.step({a: env.action_space(a).sample() for a in env.agents})
    env.close()


def test_any_task_config_runs_with_several_cars_and_keeps_its_spaces() -> None:
    cfg = load_scenario(scenario_path("CombinedControlPixels-v0"))  # alone in its own task
    env = MultiAgentDrivingEnv(cfg, n_agents=2)
    obs, _ = env.reset(seed=1)
    for a in env.possible_agents:
        assert obs[a]["image"].shape == (1, 84, 84) and obs[a]["vector"].shape == (5,)
        assert env.observation_space(a).contains(obs[a])
    ids = set(env.session.engine.vehicle_ids())
    assert {"car_0", "car_1"} <= ids  # with two cars each gets a SUMO twin: they see each other
    env.close()


def test_a_car_is_drawn_in_the_image_of_the_car_behind_it() -> None:
    from sumo_rl_drive.render import GRAY

    cfg = load_scenario(scenario_path("CombinedControlPixels-v0"))
    cfg = cfg.model_copy(
        update={"spawn": cfg.spawn.model_copy(update={"count": 200, "lanes": "all"})}
    )  # points 17.7 m apart along the road, on the next lane each
    env = MultiAgentDrivingEnv(cfg, n_agents=2)
    near, _ = env.reset(seed=0, options={"spawns": [0, 1]})
    far, _ = env.reset(seed=0, options={"spawns": [0, 100]})
    env.close()
    assert near["car_0"]["vector"].tolist() == far["car_0"]["vector"].tolist()
    drawn = (near["car_0"]["image"] == GRAY.vehicle) & (far["car_0"]["image"] != GRAY.vehicle)
    assert drawn.sum() > 20  # car_1's body, ahead on the next lane
