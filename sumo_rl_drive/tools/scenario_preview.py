"""``sumo-rl-drive scenario preview``: a scenario drawn before training on it. The map with the
spawn points, a sample of episodes' routes and targets (navigation), the roads background
traffic departs on, where flows enter (with their rates), the traffic lights' stop lines, and
the ego's first observation of the first sample episode."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from sumo_rl_drive.envs import env_id
from sumo_rl_drive.envs.scenario import load_scenario
from sumo_rl_drive.envs.spawn import through_roads
from sumo_rl_drive.maps.overview import draw_network, frame
from sumo_rl_drive.sim.netfile import read_sumolib_net

SAMPLES = 5
"""episodes (seeds 0, 1, ...) whose start, route and target are drawn"""


def preview(scenario: str | os.PathLike[str], out: str | os.PathLike[str], dpi: int = 120) -> Path:
    """Draw ``scenario`` to the PNG ``out`` (see the module); returns ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    config = load_scenario(scenario)
    kwargs: dict[str, Any] = {"scenario": scenario, "sim_isolation": "process"}
    if not config.pixels:
        kwargs["render_mode"] = "rgb_array"
    env = gym.make(env_id(config.name), **kwargs)
    try:
        core: Any = env.unwrapped
        road = core.road
        starts: list[Any] = []
        routes: list[tuple[str, ...]] = []
        targets: list[tuple[float, float]] = []
        first: np.ndarray | None = None
        for seed in range(SAMPLES):
            obs, _ = env.reset(seed=seed)
            if first is None:
                pixels = isinstance(obs, dict) and "image" in obs
                first = np.asarray(obs["image"][-1] if pixels else env.render())
            starts.append(core.ego.pose)
            nav = getattr(core, "navigator", None)
            if nav is not None and nav.plan is not None:
                routes.append(nav.plan.route.edges)
                targets.append(nav.target_xy)
    finally:
        env.close()
    net = read_sumolib_net(core.net_path)
    xmin, ymin, xmax, ymax = net.getBoundary()
    span = max(xmax - xmin, ymax - ymin, 1.0)
    fig, (ax, side) = plt.subplots(1, 2, figsize=(15, 7.5), width_ratios=(2, 1))
    draw_network(ax, net, span)
    t = config.traffic
    if t.count != 0 and (t.count is not None or t.density > 0.0):
        through = through_roads(road)
        for lane in road.lanes.values():
            if not lane.internal and lane.road in through:
                ax.plot(*lane.shape[:, :2].T, color="#e0a000", lw=2.5, alpha=0.6, zorder=7)
        ax.plot([], [], color="#e0a000", lw=2.5, label="background traffic departs here")
    for i, flow in enumerate(t.flows):
        entry = road.lane(f"{flow.edges[0]}_{_first_lane(road, flow.edges[0])}").shape[:, :2]
        ax.plot(*entry.T, color="#00b8c8", lw=4, zorder=8, label="flows enter" if i == 0 else None)
        ax.annotate(f"{flow.rate:g} veh/h", entry[0], fontsize=7, color="#007f8a", zorder=12)
    if road.signals:
        ends = np.array([road.lanes[s.lane].shape[-1, :2] for s in road.signals])
        ax.scatter(*ends.T, marker="s", s=10, color="#ff00ff", zorder=8, label="traffic lights")
    pts = np.array([road.point_at(lane, s)[:2] for lane, s in core.spawns])
    ax.scatter(*pts.T, s=12, color="#1f77b4", zorder=8, label=f"{len(pts)} spawn points")
    for i, edges in enumerate(routes):
        line = np.concatenate(
            [road.lane(f"{e}_{_first_lane(road, e)}").shape[:, :2] for e in edges]
        )
        ax.plot(*line.T, lw=2, zorder=9, label="sample routes" if i == 0 else None)
    if targets:
        ax.scatter(*np.array(targets).T, marker="*", s=160, color="red", zorder=10, label="targets")
    for pose in starts:
        if pose is not None:
            x, y, _ = road.point_at(pose.lane, pose.s)
            ax.scatter([x], [y], marker="^", s=60, color="black", zorder=11)
    ax.scatter([], [], marker="^", color="black", label=f"starts of seeds 0-{SAMPLES - 1}")
    frame(ax, (xmin, ymin, xmax, ymax))
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"{config.name} on {Path(core.net_path).name} ({config.vehicle_class})")
    if first is not None:
        side.imshow(first, cmap="gray" if first.ndim == 2 else None, vmin=0, vmax=255)
    side.set_axis_off()
    side.set_title("the ego's first observation (seed 0)" if config.pixels else "seed 0, frame")
    target = Path(out)
    target.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(target, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return target


def _first_lane(road: Any, edge: str) -> int:
    return min(v.index for v in road.lanes.values() if v.road == edge and not v.internal)


__all__ = ["preview"]
