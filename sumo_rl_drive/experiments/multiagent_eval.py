"""Evaluation of the multi-agent tasks: a shared policy, or every car's classical controller,
over fixed-seed multi-agent episodes (every car's episode counts), the training and evaluation
envs of a multi-agent run (:func:`train_and_eval_envs`, the training one a
:class:`~sumo_rl_drive.vector.parameter_sharing.ParameterSharingVecEnv`), and the baselines'
table for several numbers of cars (``python -m sumo_rl_drive.experiments.multiagent_eval
--agents 2 4 8 --json out.json``)."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from sumo_rl_drive.experiments.evaluation import EVAL_SEEDS, EpisodeResult, EvalResult, eval_seeds
from sumo_rl_drive.multiagent import MULTIAGENT_ENVS, SINGLE_AGENT_TASK, parallel_env
from sumo_rl_drive.multiagent.driving import MultiAgentDrivingEnv
from sumo_rl_drive.vector.parameter_sharing import ParameterSharingVecEnv, stack_observations


@dataclass(frozen=True)
class MultiAgentEval:
    """An evaluation over fixed-seed multi-agent episodes: ``result`` counts every car's
    episode (cars × seeds); ``ego_collision_episodes`` is how many of the multi-agent
    episodes saw two of our cars collide."""

    result: EvalResult
    episodes: int
    ego_collision_episodes: int


def run_multiagent_episodes(
    env: MultiAgentDrivingEnv,
    act: Callable[[dict[str, Any]], dict[str, Any]],
    seeds: Sequence[int] = EVAL_SEEDS,
    on_reset: Callable[[], None] | None = None,
) -> MultiAgentEval:
    """One multi-agent episode per seed, ``act(observations) -> actions`` for the live cars;
    each car's own episode (until it leaves or the time limit) is one :class:`EpisodeResult`."""
    results, ego = [], 0
    for seed in seeds:
        obs, _ = env.reset(seed=int(seed))
        if on_reset is not None:
            on_reset()
        returns = dict.fromkeys(env.possible_agents, 0.0)
        lengths = dict.fromkeys(env.possible_agents, 0)
        crashed = False
        while env.agents:
            obs, rewards, terms, truncs, infos = env.step(act(obs))
            for a, r in rewards.items():
                returns[a] += float(r)
                lengths[a] += 1
                if terms[a] or truncs[a]:
                    success = bool(infos[a]["is_success"])
                    crashed |= infos[a]["collision"] == "ego"
                    results.append(
                        EpisodeResult(
                            int(seed), returns[a], lengths[a], terms[a], truncs[a], success
                        )
                    )
        ego += crashed
    return MultiAgentEval(EvalResult.from_episodes(results), len(seeds), ego)


def evaluate_multiagent_model(
    model: Any, env: MultiAgentDrivingEnv, seeds: Sequence[int] = EVAL_SEEDS
) -> MultiAgentEval:
    """The shared deterministic policy of an SB3 model driving every car."""
    norm = model.get_vec_normalize_env()
    space = env.observation_space(env.possible_agents[0])

    def act(obs: dict[str, Any]) -> dict[str, Any]:
        live = list(env.agents)
        batch = stack_observations(space, [obs[a] for a in live])
        if norm is not None:
            batch = norm.normalize_obs(batch)
        actions, _ = model.predict(batch, deterministic=True)
        return {a: actions[i] for i, a in enumerate(live)}

    return run_multiagent_episodes(env, act, seeds)


def evaluate_multiagent_baseline(
    env: MultiAgentDrivingEnv, seeds: Sequence[int] = EVAL_SEEDS
) -> MultiAgentEval:
    """The single-agent task's classical controller driving every car (one per car)."""
    from sumo_rl_drive.baselines import make_baseline

    controllers = {
        a: make_baseline(SINGLE_AGENT_TASK[env.config.name]) for a in env.possible_agents
    }

    def reset() -> None:
        for a, c in controllers.items():
            c.reset(env.cars[a])

    def act(_obs: dict[str, Any]) -> dict[str, Any]:
        return {a: controllers[a].act(env.cars[a]) for a in env.agents}

    return run_multiagent_episodes(env, act, seeds, on_reset=reset)


def train_and_eval_envs(
    spec: Any, action_type: str, seeds: Sequence[int]
) -> tuple[ParameterSharingVecEnv, MultiAgentDrivingEnv, Callable[[Any], EvalResult]]:
    """For a run of a multi-agent task (``spec``: a RunSpec with ``agents``): the training
    VecEnv (one slot per car), the evaluation env (the same task and number of cars) and the
    evaluation of a model on it (every car's episode counts)."""
    kwargs = {"n_agents": spec.agents, "action_type": action_type}
    if spec.scenario is not None:
        kwargs["scenario"] = spec.scenario
    train = ParameterSharingVecEnv(
        parallel_env(spec.task, sim_isolation=spec.sim_isolation, **kwargs), seed=spec.seed
    )
    evaluation = parallel_env(spec.task, **kwargs)
    return train, evaluation, lambda m: evaluate_multiagent_model(m, evaluation, seeds).result


def baseline_of(spec: Any, seeds: Sequence[int]) -> EvalResult:
    """The baseline controllers driving every car of a run's task on its evaluation seeds."""
    extra = {} if spec.scenario is None else {"scenario": spec.scenario}
    env = parallel_env(spec.task, n_agents=spec.agents, **extra)
    try:
        return evaluate_multiagent_baseline(env, seeds).result
    finally:
        env.close()


@dataclass(frozen=True)
class BaselineRow:
    """One task and number of cars over fixed-seed episodes (each car's episode counted)."""

    task: str
    agents: int
    episodes: int  # multi-agent episodes
    car_episodes: int
    reward_per_step: float
    termination_rate: float
    success_rate: float
    mean_length: float
    ego_collision_episodes: int  # multi-agent episodes in which two of our cars collided


def baseline_rows(tasks: list[str], agents: list[int], episodes: int = 5) -> list[BaselineRow]:
    """The baseline controllers on ``tasks`` for each number of cars (seeds 1000, ...)."""
    rows = []
    for task in tasks:
        for n in agents:
            env = parallel_env(task, n_agents=n)
            try:
                ev = evaluate_multiagent_baseline(env, eval_seeds(episodes))
            finally:
                env.close()
            r = ev.result
            rows.append(
                BaselineRow(
                    task,
                    n,
                    ev.episodes,
                    r.episodes,
                    r.mean_reward_per_step,
                    r.termination_rate,
                    r.success_rate,
                    r.mean_length,
                    ev.ego_collision_episodes,
                )
            )
    return rows


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--tasks", nargs="*", default=list(MULTIAGENT_ENVS))
    p.add_argument("--agents", nargs="*", type=int, default=[2, 4, 8])
    p.add_argument("--episodes", type=int, default=5)
    p.add_argument("--json")
    args = p.parse_args(argv)
    rows = baseline_rows(args.tasks, args.agents, args.episodes)
    out: list[dict[str, Any]] = [r.__dict__ for r in rows]
    for r in out:
        print(r, flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
