"""A study's runs as subprocesses of this machine, ``workers`` at a time (``--workers K``).

:func:`run_local` starts one ``sumo-rl-drive train ... --resume`` process per unfinished run
(:meth:`~sumo_rl_drive.experiments.study.StudyRun.command`): the main grid's, then the arms'
(:meth:`~sumo_rl_drive.experiments.study.StudySpec.all_runs`, into ``<out>/arms/<arm>/``), at
most ``workers`` at once from one queue, each writing its output to its own log next to its
folder (:func:`~sumo_rl_drive.experiments.study.log_path`, appended to on every start). A run
whose folder already holds ``result.json`` is skipped without a process; a run that fails is
reported with its exit code, log and the log's last line, and the others go on. On Linux every
run's process gets SIGTERM when the runner dies, so a study killed and started again never has
two processes training the same run folder.

:class:`StudyReport` is what a study run returns (also from the Ray runner).
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import json
import os
import shlex
import signal
import subprocess
import sys
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import IO, Any, Literal, NamedTuple

from sumo_rl_drive.experiments.study import StudyError, StudyRun, StudySpec

RunStatus = Literal["finished", "skipped", "failed"]
"""``finished``: trained (or resumed) to its end now; ``skipped``: already finished before the
study started; ``failed``: its process ended with an error (see its log)."""


@dataclasses.dataclass(frozen=True)
class RunOutcome:
    """How one run of a study ended."""

    label: str
    status: RunStatus
    folder: Path
    log: Path
    returncode: int | None = None
    """Exit status of its last process (none: no process was started, or a Ray trial failed:
    the status is in its log)."""
    wall_s: float = 0.0
    """Wall-clock time of its processes in this study run [s]."""
    attempts: int = 0
    """Processes started for it in this study run (more than 1: Ray retried it)."""
    error: str = ""
    """A failed run's reason: the last line of its log."""
    arm: str | None = None
    """The study's arm it belongs to (none: the main grid)."""


@dataclasses.dataclass(frozen=True)
class StudyReport:
    """The outcomes of a study's runs, in the order of :meth:`StudySpec.all_runs` (the main
    grid's, then each arm's)."""

    name: str
    outcomes: tuple[RunOutcome, ...]

    def of(self, status: RunStatus) -> tuple[RunOutcome, ...]:
        return tuple(o for o in self.outcomes if o.status == status)

    @property
    def exit_code(self) -> int:
        """0 when no run failed, else 1."""
        return 1 if self.of("failed") else 0

    def as_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "outcomes": [
                {**dataclasses.asdict(o), "folder": str(o.folder), "log": str(o.log)}
                for o in self.outcomes
            ],
        }

    def write(self, path: Path) -> None:
        """The report as JSON (the study's folder keeps the last one)."""
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(self.as_dict(), indent=2))


class Counts(NamedTuple):
    """Where a study stands: runs in all, done (finished or skipped), running, failed."""

    total: int
    done: int
    running: int
    failed: int


EventSink = Callable[[str, Counts], None]
"""Receives one line per event (a run started, ended, failed) and the counts after it."""


def log_header(study: str, command: list[str]) -> str:
    """The line written to a run's log before each of its processes."""
    stamp = datetime.datetime.now().isoformat(timespec="seconds")
    return f"# study {study}, {stamp}: {shlex.join(command)}\n"


def last_line(log: Path) -> str:
    """The last non-empty line of a log (its error, when the run failed)."""
    try:
        with log.open("rb") as handle:
            handle.seek(0, 2)
            handle.seek(max(0, handle.tell() - 8192))
            tail = handle.read().decode(errors="replace")
    except OSError:
        return ""
    lines = [line.strip() for line in tail.splitlines() if line.strip()]
    return lines[-1] if lines else ""


def process_env(threads: int, base: Mapping[str, str] | None = None) -> dict[str, str]:
    """The environment of a run's process: ``base`` (default ``os.environ``) with the BLAS and
    OpenMP thread counts set to the run's cores."""
    env = dict(os.environ if base is None else base)
    for name in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        env[name] = str(threads)
    return env


def die_with_parent() -> Callable[[], None] | None:
    """A ``preexec_fn`` that has the child get SIGTERM when its parent thread dies (Linux's
    ``PR_SET_PDEATHSIG``), or none elsewhere. libc is loaded here, in the parent."""
    if not sys.platform.startswith("linux"):
        return None
    import ctypes

    try:
        prctl = ctypes.CDLL("libc.so.6", use_errno=True).prctl
    except (OSError, AttributeError):
        return None
    pr_set_pdeathsig = 1

    def preexec() -> None:
        prctl(pr_set_pdeathsig, int(signal.SIGTERM))

    return preexec


def outcome_of(
    run: StudyRun, returncode: int | None, wall_s: float, attempts: int = 1
) -> RunOutcome:
    """A run's outcome after its process ended with ``returncode`` (none: failed, status not
    known here)."""
    folder, log = run.folder, run.log
    if returncode == 0 and run.finished():
        return RunOutcome(run.label, "finished", folder, log, 0, wall_s, attempts, arm=run.arm)
    error = last_line(log) if returncode != 0 else "exited without writing result.json"
    return RunOutcome(
        run.label, "failed", folder, log, returncode, wall_s, attempts, error, run.arm
    )


def skipped(run: StudyRun) -> RunOutcome:
    """The outcome of a run finished before the study started."""
    return RunOutcome(run.label, "skipped", run.folder, run.log, arm=run.arm)


@dataclasses.dataclass
class _Process:
    run: StudyRun
    popen: subprocess.Popen[bytes]
    log: IO[str]
    started: float


def _start(spec: StudySpec, run: StudyRun, preexec: Callable[[], None] | None) -> _Process:
    log = run.log
    log.parent.mkdir(parents=True, exist_ok=True)
    command = run.command()
    handle = log.open("a")
    handle.write(log_header(spec.name, command))
    handle.flush()
    popen = subprocess.Popen(
        command,
        stdin=subprocess.DEVNULL,
        stdout=handle,
        stderr=subprocess.STDOUT,
        env=process_env(spec.resources.cpus),
        preexec_fn=preexec,  # only prctl, libc loaded before the fork
    )
    return _Process(run, popen, handle, time.monotonic())


def _stop(processes: list[_Process], grace_s: float = 10.0) -> None:
    for proc in processes:
        if proc.popen.poll() is None:
            proc.popen.terminate()
    deadline = time.monotonic() + grace_s
    for proc in processes:
        try:
            proc.popen.wait(max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            proc.popen.kill()
            proc.popen.wait()
        proc.log.close()


def _interrupt(_signum: int, _frame: object) -> None:
    raise KeyboardInterrupt


def run_local(
    spec: StudySpec,
    out: str | Path = "runs",
    workers: int = 1,
    *,
    on_event: EventSink | None = None,
    poll_s: float = 0.2,
) -> StudyReport:
    """Train the study's unfinished runs, the main grid's then the arms', ``workers``
    processes at a time.

    Interrupted (Ctrl-C, or SIGTERM when called from the main thread), it stops its processes
    (each resumes from its last checkpoint when the study is started again) and re-raises.

    Raises:
        StudyError: ``workers`` below 1.
    """
    if workers < 1:
        raise StudyError(f"--workers must be at least 1, got {workers}")
    root = Path(out).absolute()
    note: EventSink = on_event or (lambda _line, _counts: None)
    runs = spec.all_runs(root)
    outcomes: dict[str, RunOutcome] = {}
    queue: deque[StudyRun] = deque()
    for run in runs:
        if run.finished():
            outcomes[run.label] = skipped(run)
        else:
            queue.append(run)
    running: list[_Process] = []

    def counts() -> Counts:
        failed = sum(o.status == "failed" for o in outcomes.values())
        return Counts(len(runs), len(outcomes) - failed, len(running), failed)

    if outcomes:
        note(f"{len(outcomes)} of {len(runs)} runs already finished, skipped", counts())
    preexec = die_with_parent()
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _interrupt) if main_thread else None
    try:
        while queue or running:
            while queue and len(running) < workers:
                proc = _start(spec, queue.popleft(), preexec)
                running.append(proc)
                note(f"started {proc.run.label} (log {proc.run.log})", counts())
            time.sleep(poll_s)
            for proc in [p for p in running if p.popen.poll() is not None]:
                running.remove(proc)
                proc.log.close()
                wall = time.monotonic() - proc.started
                outcome = outcome_of(proc.run, proc.popen.returncode, wall)
                outcomes[outcome.label] = outcome
                if outcome.status == "failed":
                    line = f"FAILED {outcome.label} (exit {outcome.returncode}, log {outcome.log})"
                    note(line + (f": {outcome.error}" if outcome.error else ""), counts())
                else:
                    note(f"finished {outcome.label} in {wall:.0f} s", counts())
    except BaseException:
        _stop(running)
        raise
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)
    return StudyReport(spec.name, tuple(outcomes[r.label] for r in runs))


@contextlib.contextmanager
def live_summary(console: Any, title: str) -> Iterator[EventSink]:
    """A rich progress line of done / running / failed runs; each event printed above it."""
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    with Progress(
        TextColumn("[bold]{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[state]}"),
        TimeElapsedColumn(),
        console=console,
        auto_refresh=False,  # no refresh thread: the runner forks its processes
    ) as progress:
        task = progress.add_task(title, total=None, state="")

        def sink(line: str, counts: Counts) -> None:
            progress.console.print(line, markup=False, highlight=False, soft_wrap=True)
            progress.update(
                task,
                total=counts.total,
                completed=counts.done + counts.failed,
                state=f"running {counts.running}, failed {counts.failed}",
            )
            progress.refresh()

        yield sink


__all__ = [
    "Counts",
    "EventSink",
    "RunOutcome",
    "RunStatus",
    "StudyReport",
    "die_with_parent",
    "last_line",
    "live_summary",
    "log_header",
    "outcome_of",
    "process_env",
    "run_local",
    "skipped",
]
