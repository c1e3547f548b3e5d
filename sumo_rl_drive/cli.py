"""The ``sumo-rl-drive`` command."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, get_args

from rich.console import Console
from rich.table import Table

from sumo_rl_drive.errors import ConfigError, SumoRlDriveError, one_line

console = Console(width=None if sys.stdout.isatty() else 140)


def _cmd_networks_build(args: argparse.Namespace) -> int:
    from sumo_rl_drive.maps import build_map

    for name in args.maps:
        out = build_map(name, Path(args.output) if args.output else None)
        console.print(f"built {name} -> {out}")
    return 0


def _cmd_networks_render(args: argparse.Namespace) -> int:
    from sumo_rl_drive.maps.overview import render_overview

    out_dir = Path(args.output)
    for name in args.maps:
        stem = Path(name).name.removesuffix(".gz").removesuffix(".net.xml")
        out = render_overview(name, out_dir / f"{stem}.png", dpi=args.dpi)
        console.print(f"rendered {name} -> {out}")
    return 0


def _cmd_soak(args: argparse.Namespace) -> int:
    from sumo_rl_drive.soak import format_sample, soak, summary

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
    from sumo_rl_drive.isolation_bench import bench_isolation, bench_training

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
    from sumo_rl_drive.vec_bench import DEFAULT_TASKS, bench_vec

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
    from sumo_rl_drive.multiagent.bench import run_cli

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
    from sumo_rl_drive.bench import bench_against_peer, bench_reset_options, bench_sim
    from sumo_rl_drive.sim import TrafficConfig

    results: dict[str, object] = {}
    _check_tasks(args.tasks)  # bad input is refused before anything is measured
    traffic = _validated(TrafficConfig, "bench --density", density=args.density)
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
        from sumo_rl_drive.render.bench import measure_render_cost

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


def _check_tasks(tasks: Sequence[str]) -> None:
    from sumo_rl_drive.envs import ENVS

    unknown = [t for t in tasks if t.split("/")[-1] not in ENVS]
    if unknown:
        raise ConfigError(f"unknown task(s) {', '.join(unknown)}; known tasks: {', '.join(ENVS)}")


def _cmd_demo(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from sumo_rl_drive.sim import SumoSession, TrafficConfig

    for name in args.maps:
        with SumoSession(name, seed=args.seed) as s:
            e = s.local_engine
            e.configure_traffic(_validated(TrafficConfig, "demo --density", density=args.density))
            s.reset(args.seed)
            for _ in tqdm(range(args.steps), desc=f"traffic on {name}", unit="step"):
                e.step()
            c = e.counters
            console.print(
                f"{name}: {e.traffic.count()} vehicles, {c.steps} steps "
                f"({c.steps * 0.1:.0f} s simulated), teleports {c.teleports}, "
                f"SUMO collisions {c.collisions}, {e.traffic.stats}"
            )
    return 0


def _eval_row(table: Table, name: str, ev: dict[str, Any], navigation: bool) -> None:
    cells = [
        name,
        f"{ev['reward_per_step']:.3f}",
        f"{ev['termination_rate']:.0%}",
        f"{ev['mean_length']:.0f}",
    ]
    if navigation:
        cells.append(f"{ev['success_rate']:.0%}")
    table.add_row(*cells)


def _cmd_train(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments.run import RunSpec, parse_overrides, train_run

    spec = _validated(
        RunSpec,
        "train",
        task=args.task,
        algo=args.algo,
        seed=args.seed,
        steps=args.steps,
        n_envs=args.n_envs,
        eval_every=args.eval_every,
        eval_episodes=args.eval_episodes,
        overrides=parse_overrides(args.set or []),
        device=args.device,
        torch_threads=args.threads,
        baseline=args.baseline,
        hyperparameter_root=args.hyperparameters,
        keep_checkpoints=args.keep_checkpoints,
        sim_isolation=args.sim_isolation,
        agents=args.agents,
    )
    spec.hyperparameters()  # a bad file or override is refused before anything is printed
    console.print(
        f"training {spec.algo} on {spec.task} for {spec.steps:,} steps (seed {spec.seed}, "
        + (
            f"{spec.agents} cars, one shared policy"
            if spec.agents
            else f"{spec.n_envs} env{'s' if spec.n_envs > 1 else ''}"
        )
        + f"); run folder: "
        f"{spec.folder(args.out)}"
    )
    result = train_run(
        spec, args.out, resume=args.resume, progress=not args.no_progress, log=console.print
    )
    navigation = "Navigation" in spec.task
    ev = result.final
    table = Table(
        title=f"{spec.task}: deterministic policy over {spec.eval_episodes} fixed-seed episodes"
    )
    for col in ("policy", "reward / step", "termination rate", "mean length"):
        table.add_column(col, justify="right")
    if navigation:
        table.add_column("success rate", justify="right")
    _eval_row(table, f"{spec.algo} ({result.steps:,} steps)", ev, navigation)
    if result.best["env_steps"] != ev["env_steps"]:
        _eval_row(table, f"{spec.algo}, best ({result.best['env_steps']:,} steps)",
                  result.best, navigation)  # fmt: skip
    if result.baseline is not None:
        base = dict(result.baseline, reward_per_step=result.baseline["mean_reward_per_step"])
        _eval_row(table, "baseline controller", base, navigation)
    console.print(table)
    console.print(
        f"run folder: {result.folder} (trained in {result.wall_s:.0f} s, "
        f"{result.train_steps_per_s:.0f} steps/s)"
    )
    return 0


def _cmd_study(args: argparse.Namespace) -> int:
    import shlex

    from sumo_rl_drive.experiments.local_runner import live_summary, run_local
    from sumo_rl_drive.experiments.study import is_finished, load_study, study_dir, train_command

    spec = load_study(args.spec)
    runs = spec.runs()
    if args.workers is not None and args.workers < 1:
        raise ConfigError(f"--workers must be at least 1, got {args.workers}")
    if args.dry_run:
        for run in runs:
            mark = "# finished, skipped: " if is_finished(run, args.out) else ""
            line = mark + shlex.join(train_command(run, args.out))
            console.print(line, markup=False, highlight=False, soft_wrap=True)
        return 0
    where = "this machine" if args.ray is None else f"Ray ({args.ray or 'local'})"
    console.print(
        f"study {spec.name}: {len(runs)} runs on {where}; run folders in "
        f"{Path(args.out).absolute()}"
    )
    try:
        with live_summary(console, spec.name) as on_event:
            if args.ray is None:
                workers = 1 if args.workers is None else args.workers
                report = run_local(spec, args.out, workers, on_event=on_event)
            else:
                from sumo_rl_drive.experiments.ray_runner import run_ray

                report = run_ray(
                    spec, args.out, args.ray or None, workers=args.workers,
                    max_failures=args.max_failures, on_event=on_event,
                )  # fmt: skip
    except KeyboardInterrupt:
        console.print(f"study {spec.name} interrupted: the same command resumes it")
        return 130
    report.write(study_dir(spec, args.out) / "report.json")
    failed = report.of("failed")
    console.print(
        f"study {spec.name}: {len(report.of('finished'))} finished, "
        f"{len(report.of('skipped'))} skipped, {len(failed)} failed"
    )
    for o in failed:
        line = f"  failed: {o.label}: log {o.log}" + (f": {o.error}" if o.error else "")
        console.print(line, markup=False, highlight=False, soft_wrap=True)
    return report.exit_code


def _add_study_parser(sub: Any) -> None:
    st = sub.add_parser(
        "study",
        help="the runs of a study file, each its own process (local workers or Ray Tune)",
    )
    st.add_argument(
        "spec",
        help="study file (YAML), e.g. train/studies/smoke.yaml; where no such file exists, the "
        "package's own study of that name (train/studies/), in any folder",
    )
    st.add_argument(
        "--workers", type=int,
        help="runs at once (default 1; with --ray: the local Ray's CPUs are workers x cpus)",
    )  # fmt: skip
    st.add_argument(
        "--ray", nargs="?", const="", metavar="ADDRESS",
        help="run the runs as Ray Tune trials: on a local Ray, or on the cluster at ADDRESS "
        "(needs the 'scale' extra; on a cluster --out must be shared by every node)",
    )  # fmt: skip
    st.add_argument(
        "--max-failures", type=int, default=1,
        help="with --ray: times a failed trial is started again (it resumes)",
    )  # fmt: skip
    st.add_argument("--out", default="runs", help="folder of the run folders")
    st.add_argument("--dry-run", action="store_true", help="print the runs' commands only")
    st.set_defaults(func=_cmd_study)


def _cmd_report(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments.report import write_report

    report = write_report(args.runs_dir, args.out, args.metric, reps=args.reps)
    for note in report.runs.notes:
        console.print(f"not read: {note}", markup=False, highlight=False, soft_wrap=True)
    runs = len(report.runs.runs)
    partial = sum(not run.finished for run in report.runs.runs)
    console.print(
        f"report over {runs} run{'s' * (runs != 1)} ({partial} partial) of "
        f"{len(report.tasks)} task(s): {report.markdown} ({len(report.figures)} figures)",
        markup=False, highlight=False, soft_wrap=True,
    )  # fmt: skip
    return 0


def _add_report_parser(sub: Any) -> None:
    rp = sub.add_parser(
        "report",
        help="learning and training curves, final-performance tables (IQM, bootstrap CIs) and "
        "probabilities of improvement over the runs in a folder: report.md and PNGs",
    )
    rp.add_argument("runs_dir", metavar="RUNS_DIR", help="folder of the run folders (train --out)")
    rp.add_argument("--out", metavar="DIR", help="report folder (default: RUNS_DIR/report)")
    rp.add_argument(
        "--metric", default="reward_per_step", choices=["reward_per_step", "mean_return"],
        help="evaluation metric of the curves and tables (training curves: its per-episode twin)",
    )  # fmt: skip
    rp.add_argument(
        "--reps", type=int, default=2000, help="bootstrap resamples per estimate (seed fixed)"
    )
    rp.set_defaults(func=_cmd_report)


def _validated(model: Any, what: str, **values: Any) -> Any:
    """``model(**values)``, a validation error turned into one line per problem."""
    from pydantic import ValidationError

    try:
        return model(**values)
    except ValidationError as exc:
        problems = "; ".join(
            f"{'.'.join(str(k) for k in err['loc'])}: {err['msg'].removeprefix('Value error, ')}"
            for err in exc.errors()
        )
        raise ConfigError(f"{what}: {problems}") from None


def _cmd_record(args: argparse.Namespace) -> int:
    from sumo_rl_drive.experiments import record

    if args.step is not None and not args.run:
        raise ConfigError("record: --step needs --run (a checkpoint of a run)")
    if args.run:
        driver = record.run_driver(args.run, args.step)
        name = "model" if args.step is None else f"model_{args.step}"
        default_out = Path(args.run) / "videos" / f"{name}_seed{args.seed}.mp4"
    else:
        driver = record.baseline_driver(args.task or "LaneKeepingPixels-v0")
        default_out = Path("docs/render")
    out = Path(args.out) if args.out else default_out
    if out.suffix == ".mp4":
        r = record.video(driver, out, args.seed, args.steps)
        console.print(
            f"wrote {r.path} ({r.frames} frames, {r.size[1]}x{r.size[0]}, {record.FPS} fps): "
            f"{r.driver}, seed {r.seed}, {r.steps} steps, return {r.episode_return:.3f}, "
            f"{r.ending}",
            markup=False, highlight=False, soft_wrap=True,
        )  # fmt: skip
    else:
        steps = record.SNAPSHOT_STEPS if args.steps is None else args.steps
        for path in record.snapshot(driver, out, args.seed, steps):
            console.print(f"wrote {path}")
    return 0


def _cmd_zoo(args: argparse.Namespace) -> int:
    if args.command == "export":
        from sumo_rl_drive.zoo.logs import export_runs

        ex = argparse.ArgumentParser(prog="sumo-rl-drive zoo export")
        ex.add_argument("runs_dir", nargs="?", default="runs", help="folder of the run folders")
        ex.add_argument("--out", default="logs", help="rl-zoo3 log folder to write")
        opts = ex.parse_args(args.zoo_args)
        for folder in export_runs(opts.runs_dir, opts.out):
            console.print(f"wrote {folder}")
        return 0
    from sumo_rl_drive.zoo import run

    run(args.command, args.zoo_args)
    return 0


def _add_zoo_parser(sub: Any) -> None:
    zoo = sub.add_parser(
        "zoo",
        help="rl-zoo3's train, enjoy and optimize with our algorithms and train/zoo/ files "
        "(the zoo extra); export: run folders in rl-zoo3's log layout for its plots",
        description="sumo-rl-drive zoo {train,enjoy,optimize} ARGS: rl-zoo3's own command "
        "with ARGS as given (see python -m rl_zoo3.train --help); Double DQN and IQN are "
        "added, a task id needs no namespace, train/zoo/<algo>.yml is the default --conf-file. "
        "sumo-rl-drive zoo export [RUNS_DIR] --out DIR: docs/experiments/zoo.md.",
    )
    zoo.add_argument("command", choices=["train", "enjoy", "optimize", "export"])
    zoo.add_argument("zoo_args", nargs=argparse.REMAINDER, help="arguments for rl-zoo3")
    zoo.set_defaults(func=_cmd_zoo)


def build_parser() -> argparse.ArgumentParser:
    from sumo_rl_drive.envs import ENVS
    from sumo_rl_drive.multiagent import MULTIAGENT_ENVS
    from sumo_rl_drive.sim import BUNDLED_MAPS

    maps = list(BUNDLED_MAPS)
    p = argparse.ArgumentParser(prog="sumo-rl-drive", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    net = sub.add_parser("networks", help="build or render the road networks")
    net_sub = net.add_subparsers(dest="action", required=True)
    b = net_sub.add_parser("build", help="netconvert the plain-XML sources into .net.xml")
    b.add_argument("maps", nargs="*", default=maps, help="map names (default: all)")
    b.add_argument("--output", help="output folder (default: next to the sources)")
    b.set_defaults(func=_cmd_networks_build)
    r = net_sub.add_parser("render", help="whole-map overview PNGs")
    r.add_argument("maps", nargs="*", default=maps, help="map names or .net.xml paths")
    r.add_argument("--output", default="docs/maps", help="output folder")
    r.add_argument("--dpi", type=int, default=150)
    r.set_defaults(func=_cmd_networks_render)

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

    from sumo_rl_drive.experiments import run as run_defaults

    tr = sub.add_parser(
        "train",
        help="train one algorithm on one task: checkpoints, evaluations, logs in one run folder",
    )
    tr.add_argument("--task", default=run_defaults.DEFAULT_TASK, help="task id")
    tr.add_argument(
        "--algo", default=run_defaults.DEFAULT_ALGO, help="algorithm key (dqn, ..., tqc)"
    )
    tr.add_argument("--seed", type=int, default=0, help="seed of the model and the envs")
    tr.add_argument(
        "--agents",
        type=int,
        default=None,
        help="cars of a multi-agent task, trained with one shared policy",
    )
    tr.add_argument(
        "--steps", type=int, default=run_defaults.DEFAULT_STEPS, help="environment steps"
    )
    tr.add_argument(
        "--n-envs",
        type=int,
        default=1,
        help="training envs (more than 1: make_vec_env, blocks here and in worker processes)",
    )
    tr.add_argument(
        "--set", action="append", metavar="KEY=VALUE",
        help="override a hyperparameter of the file (value in YAML; a.b=... for nested keys)",
    )  # fmt: skip
    tr.add_argument("--out", default="runs", help="folder of the run folders")
    tr.add_argument("--device", default="auto", choices=get_args(run_defaults.Device))
    tr.add_argument(
        "--eval-every", type=int, default=run_defaults.DEFAULT_EVAL_EVERY,
        help="environment steps between checkpoints (each evaluated at once)",
    )  # fmt: skip
    tr.add_argument(
        "--eval-episodes", type=int, default=run_defaults.DEFAULT_EVAL_EPISODES,
        help="fixed-seed evaluation episodes per checkpoint (seeds 1000, 1001, ...)",
    )  # fmt: skip
    tr.add_argument(
        "--resume", action="store_true",
        help="continue the run from its last checkpoint; a finished run is reported",
    )  # fmt: skip
    tr.add_argument("--threads", type=int, help="torch threads (default: torch's own)")
    tr.add_argument(
        "--sim-isolation", choices=("auto", "process", "inprocess"), default="auto",
        help="where the training envs' SUMO runs: 'process' survives a SUMO crash "
        "(see docs/simulation.md for its cost)",
    )  # fmt: skip
    tr.add_argument(
        "--keep-checkpoints", choices=get_args(run_defaults.KeepCheckpoints), default="all",
        help="keep every checkpoint model, or the latest only (all are evaluated)",
    )  # fmt: skip
    tr.add_argument(
        "--hyperparameters", metavar="DIR", help="folder of hyperparameter files (default train/)"
    )
    tr.add_argument(
        "--no-baseline", dest="baseline", action="store_false",
        help="skip the baseline controller's evaluation at the end",
    )  # fmt: skip
    tr.add_argument("--no-progress", action="store_true", help="no progress bar")
    tr.set_defaults(func=_cmd_train)

    _add_study_parser(sub)
    _add_report_parser(sub)
    _add_zoo_parser(sub)

    rec = sub.add_parser(
        "record",
        help="a video (.mp4, with overlay) or pictures (a folder) of an episode driven by a "
        "run's policy or by the task's baseline controller",
        description="Record one episode. --run replaces the former SAC-only --model option.",
    )
    who = rec.add_mutually_exclusive_group()
    who.add_argument("--run", metavar="RUN_DIR", help="a run folder of `sumo-rl-drive train`")
    who.add_argument(
        "--task", help="record the task's baseline controller (default: LaneKeepingPixels-v0)"
    )
    rec.add_argument(
        "--step", type=int, metavar="N",
        help="with --run: the checkpoint at N env steps (default: the final model, or the "
        "latest checkpoint of an unfinished run)",
    )  # fmt: skip
    rec.add_argument(
        "--out", metavar="PATH.mp4|FOLDER",
        help="a .mp4 path for a video, else a folder for PNGs (default: "
        "RUN_DIR/videos/model[_N]_seed<S>.mp4 with --run, docs/render with --task)",
    )  # fmt: skip
    rec.add_argument("--seed", type=int, default=0, help="env seed of the episode")
    rec.add_argument(
        "--steps", type=int,
        help="steps to drive (video default: the whole episode; pictures default: 300)",
    )  # fmt: skip
    rec.set_defaults(func=_cmd_record)

    demo = sub.add_parser("demo", help="run background traffic on the maps")
    demo.add_argument("--maps", nargs="*", default=maps)
    demo.add_argument("--steps", type=int, default=3000)
    demo.add_argument("--density", type=float, default=2.0, help="traffic [veh/km/lane]")
    demo.add_argument("--seed", type=int, default=0)
    demo.set_defaults(func=_cmd_demo)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    func: Callable[[argparse.Namespace], int] = args.func
    try:
        return func(args)
    except SumoRlDriveError as exc:  # bad input or a failed run: one line; a bug: its traceback
        from rich.markup import escape

        # one line, as written: no wrapping, and brackets in the message are not markup
        console.print(f"[red]error:[/red] {escape(one_line(exc))}", soft_wrap=True)
        return 2


if __name__ == "__main__":
    sys.exit(main())
