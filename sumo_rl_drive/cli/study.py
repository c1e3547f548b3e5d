"""``sumo-rl-drive study``: the runs of a study file, each its own process (local workers or
Ray)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from sumo_rl_drive.cli.common import console
from sumo_rl_drive.errors import ConfigError


def _cmd_study(args: argparse.Namespace) -> int:
    import shlex

    from sumo_rl_drive.experiments.local_runner import live_summary, run_local
    from sumo_rl_drive.experiments.study import arm_dir, load_study, study_dir

    spec = load_study(args.spec)
    runs = spec.all_runs(args.out)
    if args.workers is not None and args.workers < 1:
        raise ConfigError(f"--workers must be at least 1, got {args.workers}")
    if args.dry_run:
        for run in runs:
            mark = "# finished, skipped: " if run.finished() else ""
            line = mark + shlex.join(run.command())
            console.print(line, markup=False, highlight=False, soft_wrap=True)
        return 0
    where = "this machine" if args.ray is None else f"Ray ({args.ray or 'local'})"
    arms = ""
    if spec.arms:
        grid = sum(run.arm is None for run in runs)
        names = ", ".join(arm.name for arm in spec.arms)
        arms = f" ({grid} in the grid, {len(runs) - grid} in the arms {names})"
    console.print(
        f"study {spec.name}: {len(runs)} runs{arms} on {where}; run folders in "
        f"{Path(args.out).absolute()}"
        + (f" (the arms' in {Path(args.out).absolute() / 'arms'})" if spec.arms else ""),
        markup=False, highlight=False, soft_wrap=True,
    )  # fmt: skip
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
    for arm in spec.arms:
        mine = [o for o in report.outcomes if o.arm == arm.name]
        states = ", ".join(
            f"{sum(o.status == state for o in mine)} {state}"
            for state in ("finished", "skipped", "failed")
        )
        console.print(f"  arm {arm.name} ({arm_dir(args.out, arm.name)}): {states}")
    for o in failed:
        line = f"  failed: {o.label}: log {o.log}" + (f": {o.error}" if o.error else "")
        console.print(line, markup=False, highlight=False, soft_wrap=True)
    return report.exit_code


def add_parser(sub: Any) -> None:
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
