"""The eleven tasks: API conformance, spaces, rewards, terminations, scenario files, any network."""

from __future__ import annotations

import subprocess
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import sumo_rl_drive  # noqa: F401
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.envs.scenario import ScenarioError, load_scenario, scenario_path
from sumo_rl_drive.envs.spawn import SpawnError
from sumo_rl_drive.sim.sumo_home import sumo_binary

TASKS = sorted(ENVS)


@pytest.mark.parametrize("task", TASKS)
@pytest.mark.parametrize("action_type", ["continuous", "discrete"])
def test_checkers(task: str, action_type: str) -> None:
    env = gym.make(f"sumo_rl_drive/{task}", action_type=action_type)
    try:
        gym_check_env(env.unwrapped if env.unwrapped is env else env, skip_render_check=True)
        sb3_check_env(env, warn=True)
    finally:
        env.close()


def _inside(space: gym.Space, obs: object) -> bool:
    return bool(space.contains(obs))


@pytest.mark.parametrize("task", TASKS)
def test_random_rollout_stays_in_spaces(task: str) -> None:
    env = gym.make(f"sumo_rl_drive/{task}")
    env.action_space.seed(0)
    obs, _ = env.reset(seed=0)
    assert _inside(env.observation_space, obs)
    for _ in range(500):
        obs, reward, term, trunc, _ = env.step(env.action_space.sample())
        assert _inside(env.observation_space, obs), task
        assert -1.0 <= reward <= 1.0
        if term or trunc:
            obs, _ = env.reset()
    env.close()


def test_render_frames_of_every_task() -> None:
    for task in TASKS:
        env = gym.make(f"sumo_rl_drive/{task}", render_mode="rgb_array")
        env.reset(seed=0)
        frame = env.render()
        assert frame.shape == (480, 480, 3) and frame.dtype == np.uint8, task
        env.close()


def test_pixel_and_stacked_shapes() -> None:
    shapes = {
        "LaneKeepingPixels-v0": ((1, 84, 84), (3,)),
        "CombinedControlPixels-v0": ((1, 84, 84), (5,)),
        "AdaptiveCombinedControlPixels-v0": ((3, 84, 84), (15,)),
        "ObstacleAvoidance-v0": ((1, 84, 84), (3,)),
        "Navigation-v0": ((1, 84, 84), (6,)),
        "AdaptiveNavigation-v0": ((3, 84, 84), (18,)),
    }
    for task, (image, vector) in shapes.items():
        env = gym.make(f"sumo_rl_drive/{task}")
        assert env.observation_space["image"].shape == image
        assert env.observation_space["vector"].shape == vector
        env.close()
    vectors = {"CruiseControl-v0": 3, "AdaptiveCruiseControl-v0": 5, "LaneKeeping-v0": 6}
    vectors |= {"CombinedControl-v0": 8, "AdaptiveCombinedControl-v0": 10}
    for task, n in vectors.items():
        env = gym.make(f"sumo_rl_drive/{task}")
        assert env.observation_space.shape == (n,)
        env.close()


def test_cruise_control_never_reaches_the_road_end() -> None:
    env = gym.make("sumo_rl_drive/CruiseControl-v0").unwrapped
    env.reset(seed=0)
    steps = 0
    trunc = False
    while not trunc:
        _, _, term, trunc, info = env.step(np.array([1.0], dtype=np.float32))
        steps += 1
        assert not term
    assert steps == 280
    assert info["speed"] > 150.0  # full throttle all the way
    assert env.road_left() > 500.0  # far from the end of the straight
    env.close()


def test_cruise_control_target_zero_near_the_road_end() -> None:
    env = gym.make("sumo_rl_drive/CruiseControl-v0").unwrapped
    env.reset(seed=0)
    env.ego.place("south_1", env.road.lane("south_1").length - 250.0, speed=20.0)
    _, _, _, _, info = env.step(np.array([0.0], dtype=np.float32))
    assert info["target_speed"] == 0.0
    env.close()


def test_offset_termination_and_terminal_rewards() -> None:
    env = gym.make("sumo_rl_drive/CombinedControl-v0").unwrapped
    env.reset(seed=2)
    for _ in range(600):
        _, reward, term, _, info = env.step(np.array([0.4, 0.5], dtype=np.float32))
        if term:
            break
    assert term and (abs(info["offset"]) > 1.62 or info["collision"] != "none")
    assert reward == -1.0  # the combined tasks' terminal reward
    env.close()


def test_collision_with_the_front_vehicle_terminates() -> None:
    env = gym.make("sumo_rl_drive/AdaptiveCruiseControl-v0").unwrapped
    for seed in range(10):
        env.reset(seed=seed)
        if env.state.front_distance < 100.0:
            break
    assert env.state.front_distance < 100.0, "no episode with a front vehicle"
    for _ in range(280):
        _, reward, term, trunc, info = env.step(np.array([1.0], dtype=np.float32))
        if term or trunc:
            break
    assert term and info["collision"] == "vehicle" and info["collided_with"].startswith("front.")
    assert reward == 0.0
    env.close()


def test_obstacle_collision_terminates() -> None:
    env = gym.make("sumo_rl_drive/ObstacleAvoidance-v0").unwrapped
    env.reset(seed=0)
    env.session.engine.obstacles["ego"].place(distance=40.0)
    for _ in range(400):
        _, _, term, _, info = env.step(np.array([0.0], dtype=np.float32))
        if term:
            break
    assert term and info["collision"] == "obstacle"
    env.close()


def test_navigation_info_and_instruction_near_junctions() -> None:
    env = gym.make("sumo_rl_drive/Navigation-v0").unwrapped
    env.reset(seed=0)
    plan = env.navigator.plan
    assert plan is not None and len(plan.route.edges) >= 2
    assert env.state.target_speed == 50.0
    assert env.state.distance_to_target > 0
    far = plan.steps[0].length - 60.0
    if far > 0:
        assert plan.state(f"{plan.steps[0].edge}_0", 1.0).instruction == 0
    env.close()


# ---------------------------------------------------------------------------- scenario files


def test_every_task_has_a_valid_scenario_file() -> None:
    for task in TASKS:
        cfg = load_scenario(scenario_path(task))
        assert cfg.name == task


def _write(tmp: Path, text: str) -> Path:
    p = tmp / "bad.yaml"
    p.write_text(text)
    return p


def test_scenario_typo_key(tmp_path: Path) -> None:
    text = scenario_path("LaneKeeping-v0").read_text().replace("time_limit:", "time_limmit:")
    with pytest.raises(ScenarioError, match=r"bad.yaml: invalid scenario:\n  time_limmit: unknown"):
        load_scenario(_write(tmp_path, text))


def test_scenario_bad_value(tmp_path: Path) -> None:
    text = scenario_path("LaneKeeping-v0").read_text().replace("count: 6", "count: -2")
    with pytest.raises(ScenarioError, match=r"spawn.count: Input should be greater than or equal"):
        load_scenario(_write(tmp_path, text))
    text = scenario_path("CruiseControl-v0").read_text().replace("[20.0, 130.0]", "[90.0, 20.0]")
    with pytest.raises(ScenarioError, match="target_speed: range: low"):
        load_scenario(_write(tmp_path, text))


def test_scenario_not_yaml_or_missing(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="not valid YAML"):
        load_scenario(_write(tmp_path, "name: [unclosed"))
    with pytest.raises(ScenarioError, match="scenario file not found"):
        load_scenario(tmp_path / "nope.yaml")


def test_env_takes_a_scenario_file(tmp_path: Path) -> None:
    text = scenario_path("LaneKeeping-v0").read_text().replace("time_limit: 3000", "time_limit: 7")
    env = gym.make("sumo_rl_drive/LaneKeeping-v0", scenario=str(_write(tmp_path, text)))
    env.reset(seed=0)
    steps, term, trunc = 0, False, False
    while not (term or trunc) and steps < 10:
        _, _, term, trunc, _ = env.step(np.array([0.0], dtype=np.float32))
        steps += 1
    assert trunc and steps == 7
    env.close()


def test_unknown_task() -> None:
    with pytest.raises(gym.error.Error, match="LaneKeepin"):
        gym.make("sumo_rl_drive/LaneKeepin-v0")


# ---------------------------------------------------------------------------- any network


@pytest.fixture(scope="module")
def grid_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("net") / "grid.net.xml"
    subprocess.run(
        [
            str(sumo_binary("netgenerate")), "--grid", "--grid.number", "4",
            "--grid.length", "200", "--default.lanenumber", "2", "--no-turnarounds",
            "--tls.guess", "false", "--offset.disable-normalization", "-o", str(out),
        ],
        check=True, capture_output=True,
    )  # fmt: skip
    return out


@pytest.mark.parametrize(
    "task", ["LaneKeeping-v0", "CombinedControl-v0", "Navigation-v0", "AdaptiveNavigation-v0"]
)
def test_a_generated_network(task: str, grid_net: Path) -> None:
    env = gym.make(f"sumo_rl_drive/{task}", network=str(grid_net))
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    for _ in range(50):
        obs, _, term, trunc, _ = env.step(env.action_space.sample())
        if term or trunc:
            env.reset()
    env.close()


def test_a_network_that_cannot_serve_the_task(grid_net: Path) -> None:
    # cruise control needs a 1.6 km straight; the grid's are 600 m
    with pytest.raises(SpawnError, match="straight road long enough.*needs 1600 m"):
        gym.make("sumo_rl_drive/CruiseControl-v0", network=str(grid_net))


def _line(tmp_path: Path, nodes: int) -> Path:
    out = tmp_path / f"line{nodes}.net.xml"
    subprocess.run(
        [
            str(sumo_binary("netgenerate")), "--grid", "--grid.x-number", str(nodes),
            "--grid.y-number", "1", "--grid.length", "300", "--no-turnarounds",
            "--offset.disable-normalization", "-o", str(out),
        ],
        check=True, capture_output=True,
    )  # fmt: skip
    return out


def test_navigation_on_roads_that_leave_the_map_goes_from_an_entry_to_an_exit(
    tmp_path: Path,
) -> None:
    """A straight road of two 300 m edges per direction, both ends leaving the map: no road
    comes back, so the car starts on an edge the map is entered by and drives to one it is
    left by (600 m); one edge per direction leaves no route to another road: refused."""
    env = gym.make("sumo_rl_drive/Navigation-v0", network=str(_line(tmp_path, 3)))
    try:
        core = env.unwrapped
        topo_roads = {core.road.lane(k).road for k, _ in core.spawns}
        for seed in range(3):
            env.reset(seed=seed)
            route = core.navigator.plan.route.edges
            assert route[0] in topo_roads and len(route) == 2
            assert not core.navigator.topo.choices(route[-1])  # it leaves the map
            for _ in range(50):
                env.step(np.zeros(2, np.float32))
    finally:
        env.close()
    with pytest.raises(SpawnError, match="no start road has a route of 300-1200 m"):
        gym.make("sumo_rl_drive/Navigation-v0", network=str(_line(tmp_path, 2)))


def test_spawn_option() -> None:
    env = gym.make("sumo_rl_drive/LaneKeeping-v0").unwrapped
    env.reset(seed=0, options={"spawn": 3})
    lane, _ = env.spawns[3]
    assert env.ego.last_lane == lane
    with pytest.raises(ValueError, match=r"options\['spawn'\] = 9 is not a spawn point index"):
        env.reset(seed=0, options={"spawn": 9})
    env.close()
