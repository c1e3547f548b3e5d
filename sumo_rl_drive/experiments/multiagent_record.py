"""A video of a multi-agent episode: every car driven by its baseline controller, the env's
scene frames (all cars from above) with a small overlay (step, live cars, their speeds)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from sumo_rl_drive.errors import ConfigError
from sumo_rl_drive.experiments.record import FPS, draw_overlay
from sumo_rl_drive.multiagent import SINGLE_AGENT_TASK, parallel_env


def record_multiagent(
    task: str,
    n_agents: int,
    path: str | Path,
    steps: int = 300,
    seed: int = 0,
    spawns: Sequence[int] | None = None,
    size: int = 480,
) -> Path:
    """Record ``steps`` steps (or until every car's episode ended) of ``task`` with
    ``n_agents`` cars, each driven by the single-agent task's baseline controller, as an mp4
    at :data:`~sumo_rl_drive.experiments.record.FPS` frames per second (``spawns``: the
    cars' spawn point indices; None: drawn as the env draws them). Needs the ``video`` extra.
    """
    import imageio.v2 as imageio

    from sumo_rl_drive.baselines import make_baseline
    from sumo_rl_drive.multiagent.render import SceneFrame

    if steps < 1:
        raise ConfigError(f"steps must be at least 1, got {steps}")
    env: Any = parallel_env(task, n_agents=n_agents, render_mode="rgb_array")
    env._scene = SceneFrame(env.road, (size, size))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    options = {"spawns": list(spawns)} if spawns is not None else None
    controllers = {a: make_baseline(SINGLE_AGENT_TASK[task]) for a in env.possible_agents}
    try:
        env.reset(seed=seed, options=options)
        for a, c in controllers.items():
            c.reset(env.cars[a])
        writer: Any
        with imageio.get_writer(str(path), fps=FPS, codec="libx264", quality=7) as writer:
            for step in range(steps + 1):
                speeds = "  ".join(f"{c.state.speed_kmh:3.0f}" for c in env.live_cars)
                lines = [f"{task}  {n_agents} cars", f"step {step}  live {len(env.agents)}"]
                writer.append_data(draw_overlay(env.render(), [*lines, f"km/h {speeds}"]))
                if step == steps:
                    break
                env.step({a: controllers[a].act(env.cars[a]) for a in env.agents})
                if not env.agents:
                    break
    finally:
        env.close()
    return path
