"""``sumo-rl-drive bench``: the benchmarks (speed against a baseline measured in the same run)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from rich.table import Table

from sumo_rl_drive.cli.common import check_tasks, console, validated


def _cmd_soak(args: argparse.Namespace) -> int:
    from sumo_rl_drive.bench.soak import format_sample, soak, summary

    console.print(f"soak: {args.soak_steps:,} steps of {args.soak_task}, random actions")
    kwargs = {} if args.soak_isolation == "auto" else {"sim_isolation": args.soak_isolation}
    result = soak(
        args.soak_task,
        args.soak_steps,
        progress=lambda s: console.print(format_sample(s)),
        **kwargs,
    )
    console.print(summary(result))
    if args.json:
        Path(args.json).write_text(json.dumps(result.as_dict(), indent=1))
        console.print(f"wrote {args.json}")
    return 0 if result.error is None else 1


def _cmd_isolation(args: argparse.Namespace) -> int:
    from sumo_rl_drive.bench.isolation import bench_isolation, bench_training

    rows = bench_isolation(list(args.tasks), steps=args.steps, rounds=args.rounds)
    t = Table(
        title=f"SUMO in a worker process, and the whole env in one (WorkerEnv), against in this "
        f"process (random actions, median of {args.rounds} interleaved rounds) [µs per step]"
    )
    for col in (
        "task", "step", "SUMO in worker", "×", "env in worker", "×",
        "with resets", "SUMO in worker", "×", "env in worker", "×",
    ):  # fmt: skip
        t.add_column(col, justify="right")
    for r in rows:
        t.add_row(
            r.task, f"{r.inprocess_step_us:.0f}", f"{r.process_step_us:.0f}",
            f"{r.step_ratio:.2f}", f"{r.worker_env_step_us:.0f}",
            f"{r.worker_env_step_ratio:.2f}", f"{r.inprocess_loop_us:.0f}",
            f"{r.process_loop_us:.0f}", f"{r.loop_ratio:.2f}", f"{r.worker_env_loop_us:.0f}",
            f"{r.worker_env_loop_ratio:.2f}",
        )  # fmt: skip
    console.print(t)
    results: dict[str, object] = {"isolation": [r.as_dict() for r in rows]}
    if args.isolation_train_steps:
        trainings = []
        for algo in ("sac", "dqn"):
            tr = bench_training(algo=algo, steps=args.isolation_train_steps, rounds=args.rounds)
            console.print(
                f"{algo} on {tr.task}, {tr.steps} steps: {tr.inprocess_s:.1f} s in this "
                f"process, {tr.process_s:.1f} s with a worker (× {tr.ratio:.2f})"
            )
            trainings.append(tr.as_dict())
        results["training"] = trainings
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2))
        console.print(f"wrote {args.json}")
    return 0


def _cmd_vec_bench(args: argparse.Namespace) -> int:
    from sumo_rl_drive.bench.vec import DEFAULT_TASKS, bench_vec

    tasks = args.vec_tasks or DEFAULT_TASKS
    rows = bench_vec(tasks, env_steps=args.steps, rounds=args.rounds)
    t = Table(
        title=f"vectorised envs against one env in this process (random actions, resets "
        f"included, median of {args.rounds} interleaved rounds)"
    )
    for col in ("task", "configuration", "env-steps/s", "×"):
        t.add_column(col, justify="right")
    for r in rows:
        t.add_row(r.task, r.configuration, f"{r.steps_per_s:,.0f}", f"{r.ratio:.2f}")
    console.print(t)
    if args.json:
        Path(args.json).write_text(json.dumps({"vec": [r.as_dict() for r in rows]}, indent=2))
        console.print(f"wrote {args.json}")
    return 0


def _cmd_multiagent_bench(args: argparse.Namespace) -> int:
    from sumo_rl_drive.bench.multiagent import run_cli

    return run_cli(args, console)


def _cmd_bench(args: argparse.Namespace) -> int:
    if args.multiagent:
        return _cmd_multiagent_bench(args)
    if args.soak:
        return _cmd_soak(args)
    if args.vec:
        return _cmd_vec_bench(args)
    if args.isolation:
        return _cmd_isolation(args)
    from sumo_rl_drive.bench.sim import bench_against_peer, bench_reset_options, bench_sim
    from sumo_rl_drive.sim import TrafficConfig

    results: dict[str, object] = {}
    check_tasks(args.tasks)  # bad input is refused before anything is measured
    traffic = validated(TrafficConfig, "bench --density", density=args.density)
    if args.tasks:
        comparison = bench_against_peer(
            list(args.tasks), steps=args.steps, rounds=args.rounds, peer=args.peers
        )
        env_rows = comparison.envs
        et = Table(
            title=f"environments, random actions (one process; median of {args.rounds} rounds; "
            "floor: moveToXY + simulationStep with as many vehicles in SUMO, same run)"
        )
        for col in (
            "task", "steps/s", "with resets", "with resets (CPU)", "step [µs]", "step CPU [µs]",
            "reset [ms]", "vehicles", "floor [µs]", "floor CPU [µs]", "target [µs]", "× floor",
        ):  # fmt: skip
            et.add_column(col, justify="right")
        for row in env_rows:
            d = row.as_dict()
            et.add_row(
                row.task, f"{row.steps_per_s:,.0f}", f"{row.steps_per_s_with_resets:,.0f}",
                f"{row.cpu_steps_per_s_with_resets:,.0f}", f"{row.step_us:.0f}",
                f"{row.cpu_step_us:.0f}", f"{row.reset_ms:.2f}", f"{row.vehicles:.1f}",
                f"{row.floor_step_us:.0f}", f"{row.floor_cpu_us:.0f}",
                f"{row.target_step_us:.0f}", f"{d['vs_floor']:.1f}",
            )  # fmt: skip
        console.print(et)
        results["envs"] = [
            {**r.as_dict(), "rounds_steps_per_s": comparison.env_rounds[r.task]} for r in env_rows
        ]
        peer = comparison.peer
        if args.peers and peer is None:
            console.print("highway-env not installed (pip extra 'peers'): no peer comparison")
        elif peer is not None:
            pt = Table(
                title="simulated seconds per wall-clock second (rounds interleaved with the peer)"
            )
            for col in (
                "env", "steps/s", "s per step", "sim s / s", "ours ÷ peer", "per round",
            ):  # fmt: skip
                pt.add_column(col, justify="right")
            rounds = " ".join(f"{v:.1f}" for v in comparison.peer_rounds)
            pt.add_row(
                peer.name, f"{peer.steps_per_s:.1f}", f"{peer.step_seconds:g}",
                f"{peer.sim_seconds_per_s:.1f}", "1.0", rounds,
            )  # fmt: skip
            for row in env_rows:
                ours = row.steps_per_s * 0.1
                ratios = comparison.ratios(row.task)
                pt.add_row(
                    row.task, f"{row.steps_per_s:,.0f}", "0.1", f"{ours:.0f}",
                    f"{comparison.median_ratio(row.task):.1f}",
                    " ".join(f"{r:.1f}" for r in ratios),
                )  # fmt: skip
            console.print(pt)
            results["peers"] = {
                "name": peer.name,
                "steps_per_s": peer.steps_per_s,
                "sim_seconds_per_s": peer.sim_seconds_per_s,
                "rounds_steps_per_s": comparison.peer_rounds,
                "ratio_median": {r.task: comparison.median_ratio(r.task) for r in env_rows},
                "ratio_rounds": {r.task: comparison.ratios(r.task) for r in env_rows},
            }

    if args.reset_options:
        opts = bench_reset_options(tuple(args.maps))
        t = Table(title="reset mechanisms (median, after 40 vehicles drove 50 steps)")
        for col in ("network", "option", "median [ms]", "t = 0", "re-seeds SUMO"):
            t.add_column(col)
        for o in opts:
            t.add_row(
                o.network, o.option, f"{o.median_ms:.2f}", str(o.time_zero), str(o.reseeds_sumo)
            )
        console.print(t)

    rows = bench_sim(
        tuple(args.maps),
        resets=args.resets,
        steps=args.steps,
        traffic=traffic,
    )
    table = Table(title="simulation layer (one process)")
    for col in (
        "network",
        "reset [ms]",
        "reset+traffic [ms]",
        "vehicles",
        "empty step [µs]",
        "traffic step [µs]",
        "steps/s",
        "× empty",
    ):
        table.add_column(col, justify="right")
    for r in rows:
        d = r.as_dict()
        table.add_row(
            r.network,
            f"{r.reset_ms:.2f}",
            f"{r.reset_traffic_ms:.2f}",
            str(r.vehicles),
            f"{r.empty_step_us:.1f}",
            f"{r.traffic_step_us:.1f}",
            f"{r.traffic_steps_per_s:,.0f}",
            f"{d['traffic_vs_empty']:.1f}",
        )
    console.print(table)
    if args.render:
        from sumo_rl_drive.bench.render import measure_render_cost

        cost = measure_render_cost()
        rt = Table(title="renderer alone (highway_eight, 10 vehicles)")
        for col in ("observation 84x84 [µs]", "RGB frame 480x480 [ms]", "warpAffine alone [µs]"):
            rt.add_column(col, justify="right")
        rt.add_row(
            f"{cost.observation_us:.0f}", f"{cost.frame_us / 1000:.2f}", f"{cost.warp_only_us:.0f}"
        )
        console.print(rt)
        results["render"] = cost.as_dict()
    results["sim"] = [r.as_dict() for r in rows]
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2))
        console.print(f"wrote {args.json}")
    return 0


def add_parser(sub: Any) -> None:
    from sumo_rl_drive.envs import ENVS
    from sumo_rl_drive.multiagent import MULTIAGENT_ENVS
    from sumo_rl_drive.sim import BUNDLED_MAPS

    maps = list(BUNDLED_MAPS)
    bench = sub.add_parser("bench", help="measure reset time and step cost")
    bench.add_argument("--maps", nargs="*", default=maps)
    bench.add_argument(
        "--tasks",
        nargs="*",
        default=list(ENVS),
        help="registered tasks to time (none: skip)",
    )
    bench.add_argument("--resets", type=int, default=30)
    bench.add_argument("--steps", type=int, default=3000)
    bench.add_argument(
        "--rounds",
        type=int,
        default=3,
        help="times every env (and the peer) is measured, interleaved; the median is shown",
    )
    bench.add_argument("--density", type=float, default=2.0, help="traffic [veh/km/lane]")
    bench.add_argument("--json", help="also write the results to this JSON file")
    bench.add_argument(
        "--soak",
        action="store_true",
        help="instead: a long run of one task with resets, reporting memory growth",
    )
    bench.add_argument("--soak-task", default="AdaptiveCombinedControlPixels-v0")
    bench.add_argument("--soak-steps", type=int, default=1_000_000)
    bench.add_argument(
        "--soak-isolation",
        choices=("auto", "process", "inprocess"),
        default="auto",
        help="where the soak run's SUMO runs (the env's sim_isolation)",
    )
    bench.add_argument(
        "--vec",
        action="store_true",
        help="instead: vectorised envs (SubprocVecEnv, make_vec_env) against one env in this "
        "process, --steps env-steps each",
    )
    bench.add_argument(
        "--vec-tasks", nargs="*", help="with --vec (default: LaneKeeping-v0 and its pixel variant)"
    )
    bench.add_argument(
        "--isolation",
        action="store_true",
        help="instead: time the tasks with SUMO in this process and in a worker process",
    )
    bench.add_argument(
        "--isolation-train-steps",
        type=int,
        default=0,
        help="with --isolation: also time this many steps of SAC and DQN training both ways",
    )
    bench.add_argument(
        "--multiagent",
        action="store_true",
        help="instead: agent-steps/s of the multi-agent tasks for --agents cars beside their "
        "single-agent tasks (--steps agent-steps each)",
    )
    bench.add_argument("--agents", nargs="*", type=int, default=[1, 2, 4, 8, 16])
    bench.add_argument(
        "--multiagent-policy",
        choices=("random", "baseline"),
        default="random",
        help="with --multiagent: random actions, or every car driven by its baseline "
        "controller (not timed; the cars stay on the road)",
    )
    bench.add_argument(
        "--multiagent-tasks",
        nargs="*",
        default=list(MULTIAGENT_ENVS),
    )
    bench.add_argument(
        "--reset-options", action="store_true", help="also compare the reset mechanisms"
    )
    bench.add_argument(
        "--no-render", dest="render", action="store_false", help="skip the renderer timing"
    )
    bench.add_argument(
        "--no-peers", dest="peers", action="store_false", help="skip the highway-env comparison"
    )
    bench.set_defaults(func=_cmd_bench)
