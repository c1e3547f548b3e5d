"""Write the hyperparameter files ``train/<task>/<algo>.yaml`` (11 tasks × 8 algorithms).

Usage::

    python train/generate.py          # (re)write the 2 x 88 files (and train/zoo/) next to this
    python train/generate.py --check  # exit 1 if a file differs from what would be written

Values: thesis table 4.1 where it gives one, the project's choices where a value is needed that
neither the thesis nor the library defaults give sensibly (replay size of the pixel tasks), and
the library defaults (SB3, sb3-contrib, ours) for every key a file leaves out. Each value
written carries a comment naming its source. ``tests/experiments/test_hyperparams.py`` checks
that this script reproduces the committed files; see ``docs/algorithms/hyperparameters.md``.

It also writes the CPU profile, ``train/cpu/<task>/<algo>.yaml`` (another 88 files,
``--hyperparameters cpu``): the same files, except that a pixel task learns on the features of
a frozen encoder pretrained on its privileged vector (docs/algorithms/pixels-on-cpu.md).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from sumo_rl_drive.envs import ENVS, NAMESPACE
from sumo_rl_drive.experiments.run import DEFAULT_STEPS

HERE = Path(__file__).resolve().parent
T41 = "table 4.1"
IMAGE_BYTES = 84 * 84  # one uint8 image channel [bytes]


@dataclass(frozen=True)
class Task:
    """What the files of a task depend on."""

    code: str  # the thesis' column name in table 4.1
    channels: int  # image channels of the observation (0: vector observation)
    ddpg_learning_starts: int  # table 4.1, DDPG rows (also TD3)
    ddpg_learning_starts_note: str
    action_noise: float  # table 4.1, DDPG rows (also TD3)
    width: int  # table 4.1, hidden units f_π

    @property
    def pixels(self) -> bool:
        """Whether the observation is Dict(image, vector)."""
        return self.channels > 0


_SPANS = "empty cell read as continuing {}"
_BY_ENV_CLASS: dict[str, Task] = {
    "CruiseControlEnv": Task("CC", 0, 10_000, "", 0.1, 256),
    "AdaptiveCruiseControlEnv": Task("CCA", 0, 10_000, _SPANS.format("CC"), 0.1, 256),
    "LaneKeepingEnv": Task("LK", 0, 2_000, "", 0.1, 256),
    "LaneKeepingPixelsEnv": Task("LK-PIX", 1, 3_000, "", 0.1, 256),
    "CombinedControlEnv": Task("CB", 0, 3_000, _SPANS.format("LK-PIX"), 0.15, 256),
    "CombinedControlPixelsEnv": Task("CB-PIX", 1, 3_000, _SPANS.format("LK-PIX"), 0.15, 256),
    "AdaptiveCombinedControlEnv": Task("CBA", 0, 12_000, "", 0.15, 256),
    "AdaptiveCombinedControlPixelsEnv": Task("CBA-PIX", 3, 18_000, "", 0.15, 256),
    "ObstacleAvoidanceEnv": Task("OA", 1, 18_000, _SPANS.format("CBA-PIX"), 0.15, 256),
    "NavigationEnv": Task("NAV", 1, 30_000, "", 0.15, 512),
    "AdaptiveNavigationEnv": Task("NAVA", 3, 30_000, _SPANS.format("NAV"), 0.15, 512),
}
"""The table 4.1 column of each env class (the class name of its ``ENVS`` entry)."""

TASKS: dict[str, Task] = {
    task: _BY_ENV_CLASS[path.rpartition(":")[2]] for task, path in ENVS.items()
}
"""The eleven tasks (``sumo_rl_drive.envs.ENVS``, the one list of task ids) with their columns."""

PIXEL_BUFFER_SIZE = 100_000
"""Replay capacity of the pixel tasks [transitions] (SB3's default 1e6 would need 13-40 GiB)."""

# name -> (title, library class, action_type, family)
ALGORITHMS: dict[str, tuple[str, str, str, str]] = {
    "dqn": ("DQN", "stable_baselines3.DQN", "discrete", "value"),
    "double_dqn": ("Double DQN", "sumo_rl_drive.algos.DoubleDQN", "discrete", "value"),
    "qrdqn": ("QR-DQN", "sb3_contrib.QRDQN", "discrete", "value"),
    "iqn": ("IQN", "sumo_rl_drive.algos.IQN", "discrete", "value"),
    "ddpg": ("DDPG", "stable_baselines3.DDPG", "continuous", "ddpg"),
    "td3": ("TD3", "stable_baselines3.TD3", "continuous", "ddpg"),
    "sac": ("SAC", "stable_baselines3.SAC", "continuous", "sac"),
    "tqc": ("TQC", "sb3_contrib.TQC", "continuous", "sac"),
}
"""The eight algorithms by file name."""

SHARED_POLICY = {
    "ddpg": "SharedExtractorTD3Policy",
    "td3": "SharedExtractorTD3Policy",
    "sac": "SharedExtractorSACPolicy",
    "tqc": "SharedExtractorTQCPolicy",
}

Entry = tuple[str, Any, str]  # (key, value, source comment); a list value = nested mapping

_MAIN_JOB = "project (the main job, make train, on 2 cores)"
TUNED: dict[tuple[str, str], list[Entry]] = {
    ("LaneKeeping-v0", "sac"): [
        (
            "normalize_observations",
            True,
            f"{_MAIN_JOB}: velocity ~80 km/h beside curvature ~0.005 1/m; unscaled: 0.47-0.60 "
            "reward/step after 40,000-90,000 steps",
        ),
        ("learning_rate", 0.001, f"{_MAIN_JOB}: 0.82 reward/step after 20,000 steps (3e-4: 0.62)"),
        ("gamma", 0.98, f"{_MAIN_JOB}: 0.80 reward/step after 20,000 steps (0.99: 60,000)"),
    ],
}
"""(task, algorithm) pairs whose files differ from table 4.1 and the library defaults, with the
measured reason for each value (docs/algorithms/hyperparameters.md)."""
TUNED_NET_ARCH: dict[tuple[str, str], tuple[list[int], str]] = {
    ("LaneKeeping-v0", "sac"): (
        [64, 64],
        f"{_MAIN_JOB}: ~170 steps/s here, table 4.1's 2 x 256 70-90",
    ),
}


def entries(task_id: str, algo: str) -> list[Entry]:
    """The keys of ``train/<task_id>/<algo>.yaml`` in file order, each with its source."""
    task = TASKS[task_id]
    _, _, action_type, family = ALGORITHMS[algo]
    out: list[Entry] = [("action_type", action_type, "")]
    if not task.pixels:
        out.append(("policy", "MlpPolicy", ""))
    elif action_type == "discrete":
        out.append(("policy", "MultiInputPolicy", "Dict(image, vector) observations"))
    else:
        out.append(
            ("policy", SHARED_POLICY[algo], "thesis 2.12.2: one extractor, trained by the critic")
        )
    if task.pixels:
        gib = PIXEL_BUFFER_SIZE * 2 * task.channels * IMAGE_BYTES / 2**30
        out.append(
            (
                "buffer_size",
                PIXEL_BUFFER_SIZE,
                f"project: obs + next obs of {task.channels}x84x84 uint8 = {gib:.1f} GiB",
            )
        )
    if family == "ddpg":
        # TD3 is DDPG plus three changes (thesis 2.7): it takes the DDPG rows too.
        src = f"{T41}, {task.code}" if algo == "ddpg" else f"{T41} (DDPG rows), {task.code}"
        note = task.ddpg_learning_starts_note
        starts_src = src + (f"; {note}" if note else "")
        out.append(("learning_starts", task.ddpg_learning_starts, starts_src))
        out.append(
            (
                "action_noise",
                [
                    ("type", "normal", "thesis 2.5: ε ~ N(0, σ)"),
                    ("sigma", task.action_noise, src),
                ],
                "",
            )
        )
    if algo == "td3":
        out += [
            ("policy_delay", 2, f"{T41} (= SB3 default)"),
            ("target_policy_noise", 0.2, f"{T41} (= SB3 default)"),
            ("target_noise_clip", 0.5, f"{T41} (= SB3 default)"),
        ]
    if family == "sac":
        out += [
            ("batch_size", 256, f"{T41} (= SB3 default)"),
            ("tau", 0.005, f"{T41} (= SB3 default)"),
            ("target_update_interval", 1, f"{T41}: target update C = 1 (= SB3 default)"),
            ("target_entropy", "auto", f"{T41}: -dim A (SB3 'auto')"),
        ]
    if algo == "tqc":
        out.append(("top_quantiles_to_drop_per_net", 2, f"{T41}: d (= sb3-contrib default)"))
    if algo == "iqn":
        out += [
            ("n_quantiles", 64, f"{T41}: m"),
            ("n_target_quantiles", 64, f"{T41}: m'"),
            ("n_action_quantiles", 32, f"{T41}: m~"),
        ]
    out += TUNED.get((task_id, algo), [])
    width_note = f"{T41}: 2 hidden layers of {task.width} units (f_π, used for every network)"
    width = [task.width, task.width]
    if (task_id, algo) in TUNED_NET_ARCH:
        width, width_note = TUNED_NET_ARCH[task_id, algo]
    policy_kwargs: list[Entry] = [("net_arch", width, width_note)]
    if algo == "iqn" and not task.pixels:
        # vector observations: the first hidden layer is the state embedding psi that the
        # cosine embedding multiplies (the IQN paper's learned torso), the second the head f
        policy_kwargs = [
            (
                "state_net_arch",
                [task.width],
                f"{T41}: the first of the 2 layers of {task.width} as the state embedding ψ "
                "(project: IQN paper §3, not the raw vector)",
            ),
            ("net_arch", [task.width], f"{T41}: the second layer, the head f after ψ ⊙ φ(τ)"),
        ]
    if task.pixels:
        policy_kwargs.append(
            ("features_extractor_class", "ImageVectorExtractor", "thesis 2.12.3: CNN + vector")
        )
    if algo == "tqc":
        policy_kwargs += [
            ("n_critics", 2, f"{T41}: n (= sb3-contrib default)"),
            ("n_quantiles", 25, f"{T41}: m (= sb3-contrib default)"),
        ]
    out.append(("policy_kwargs", policy_kwargs, ""))
    return out


CPU_PROFILE = "cpu"
"""Sub-folder of the CPU profile: ``train/cpu/<task>/<algo>.yaml`` (``--hyperparameters cpu``)."""
_CPU = "CPU profile"
CPU_ENCODER: list[Entry] = [
    ("target", "privileged", f"{_CPU}: regress the privileged vector of the same step"),
    ("features_dim", 64, f"{_CPU}: features per image (256 bytes in the replay buffer)"),
    ("frames", 20_000, f"{_CPU}: frames of the noisy baseline controller"),
    ("epochs", 8, _CPU),
]
"""The frozen encoder of every pixel task's CPU-profile file."""


VECTOR_SIBLING = {
    "LaneKeepingPixels-v0": "LaneKeeping-v0",
    "CombinedControlPixels-v0": "CombinedControl-v0",
    "AdaptiveCombinedControlPixels-v0": "AdaptiveCombinedControl-v0",
}
"""The vector task of the same driving problem, whose tuned values the CPU profile takes: with
a frozen encoder a pixel task learns like a vector task with more inputs."""


CPU_AS_LANE_KEEPING: dict[tuple[str, str], str] = {
    ("CombinedControlPixels-v0", "sac"): (
        "on the CPU profile seed 0 reached 0.693, 0.778, 0.855 reward/step after 10,000, "
        "20,000, 30,000 steps with these (docs/algorithms/pixels-on-cpu.md)"
    ),
}
"""Pixel tasks whose CPU-profile file takes LaneKeeping-v0's tuned values although their
vector sibling has none, with the measurement that backs it."""


def cpu_entries(task_id: str, algo: str) -> list[Entry]:
    """The keys of ``train/cpu/<task_id>/<algo>.yaml``: the thesis file's, and for a pixel task
    a frozen pretrained encoder whose features the replay buffer stores, under a plain
    multi-input MLP policy (the update then costs what a vector update costs)."""
    out = entries(task_id, algo)
    if not TASKS[task_id].pixels:
        return out
    cpu: list[Entry] = []
    for key, value, source in out:
        if key == "policy":
            cpu.append((key, "MultiInputPolicy", f"{_CPU}: MLPs on the frozen encoder's features"))
            cpu.append(("pretrained_encoder", CPU_ENCODER, ""))
        elif key == "buffer_size":
            cpu.append((key, 1_000_000, f"{_CPU}: SB3 default; a transition is < 1 kB of features"))
        elif key == "policy_kwargs":
            kept = [item for item in value if item[0] != "features_extractor_class"]
            cpu.append((key, kept, source))
        else:
            cpu.append((key, value, source))
    sibling = VECTOR_SIBLING.get(task_id)
    tuned = TUNED.get((sibling, algo), []) if sibling else []
    if (task_id, algo) in CPU_AS_LANE_KEEPING:
        sibling, note = "LaneKeeping-v0", CPU_AS_LANE_KEEPING[task_id, algo]
        tuned = [(k, v, f"{src}; {note}") for k, v, src in TUNED[sibling, algo]]
    if tuned:
        names = {key for key, _, _ in tuned}
        cpu = [item for item in cpu if item[0] not in names]
        at = next(i for i, (key, _, _) in enumerate(cpu) if key == "policy_kwargs")
        cpu[at:at] = [(key, value, f"{_CPU}, as {sibling}: {src}") for key, value, src in tuned]
    # the sibling's networks are not taken: on LaneKeepingPixels-v0 SAC (seed 0) 2 x 64 gave
    # 0.722, 0.808, 0.792 reward/step after 10,000, 20,000, 30,000 steps, 2 x 256 0.833, 0.812,
    # 0.854 (docs/algorithms/pixels-on-cpu.md)
    return cpu


def _scalar(value: Any) -> str:
    """A value in YAML flow style, as PyYAML reads it back (e.g. floats never as ``1e-4``)."""
    text = yaml.safe_dump(value, default_flow_style=True, width=1000).strip()
    return text.removesuffix("\n...").strip()


def _lines(items: list[Entry], indent: str) -> list[str]:
    lines = []
    for key, value, source in items:
        if isinstance(value, list) and value and isinstance(value[0], tuple):
            lines.append(f"{indent}{key}:" + (f"  # {source}" if source else ""))
            lines += _lines(value, indent + "  ")
        else:
            lines.append(f"{indent}{key}: {_scalar(value)}" + (f"  # {source}" if source else ""))
    return lines


def render(task_id: str, algo: str) -> str:
    """The text of ``train/<task_id>/<algo>.yaml``."""
    title, cls, action_type, _ = ALGORITHMS[algo]
    control = "relative control" if action_type == "discrete" else "absolute control"
    header = [
        f"# {title} on {task_id} ({TASKS[task_id].code}, {control}).",
        "# Generated by train/generate.py: edit the script and rerun it, not this file.",
        f"# Keys left out take the defaults of {cls}.",
        "# Sources and layout: docs/algorithms/hyperparameters.md.",
    ]
    return "\n".join(header + _lines(entries(task_id, algo), "")) + "\n"


def render_cpu(task_id: str, algo: str) -> str:
    """The text of ``train/cpu/<task_id>/<algo>.yaml``."""
    title, cls, action_type, _ = ALGORITHMS[algo]
    control = "relative control" if action_type == "discrete" else "absolute control"
    what = (
        "a frozen encoder pretrained on the privileged vector; the replay buffer stores its "
        "features"
        if TASKS[task_id].pixels
        else "the thesis file unchanged: a vector task already learns at vector cost"
    )
    header = [
        f"# {title} on {task_id} ({TASKS[task_id].code}, {control}), CPU profile:",
        f"# {what}.",
        "# Generated by train/generate.py: edit the script and rerun it, not this file.",
        f"# Keys left out take the defaults of {cls}. Selected with --hyperparameters cpu.",
        "# Sources and measurements: docs/algorithms/pixels-on-cpu.md.",
    ]
    return "\n".join(header + _lines(cpu_entries(task_id, algo), "")) + "\n"


def render_all() -> dict[Path, str]:
    """Every file's path (relative to ``train/``) and text: the thesis configuration and the
    CPU profile (``cpu/``)."""
    files = {
        Path(task_id) / f"{algo}.yaml": render(task_id, algo)
        for task_id in TASKS
        for algo in ALGORITHMS
    }
    return files | {
        Path(CPU_PROFILE) / task_id / f"{algo}.yaml": render_cpu(task_id, algo)
        for task_id in TASKS
        for algo in ALGORITHMS
    }


ZOO_NAMESPACE = NAMESPACE  # the gymnasium namespace of the tasks
ZOO_STEPS = DEFAULT_STEPS
"""``n_timesteps`` of the rl-zoo3 files: the budget of ``sumo-rl-drive train`` (its ``--steps``)."""
_ZOO_PIXEL_KWARGS = "__import__('sumo_rl_drive.algos').algos"


def _zoo_policy_kwargs(items: list[Entry], pixels: bool) -> Entry:
    """``policy_kwargs`` as rl-zoo3 reads it: a mapping, or for the pixel tasks the Python
    expression rl-zoo3 evaluates (the extractor is a class; the expression imports it)."""
    if not pixels:
        return ("policy_kwargs", items, "")
    parts, notes = [], []
    for key, value, source in items:
        code = f"{_ZOO_PIXEL_KWARGS}.{value}" if key == "features_extractor_class" else repr(value)
        parts.append(f"{key}={code}")
        notes.append(f"{key}: {source}")
    return ("policy_kwargs", "dict(" + ", ".join(parts) + ")", "; ".join(notes))


def zoo_entries(task_id: str, algo: str) -> list[Entry]:
    """The hyperparameters of ``(task_id, algo)`` in rl-zoo3's format, from :func:`entries`.

    Meta keys become rl-zoo3's: ``action_type`` -> ``env_kwargs.action_type``,
    ``normalize_observations`` -> ``normalize`` (VecNormalize arguments), ``action_noise`` ->
    ``noise_type``/``noise_std``, our policy classes by their module path; ``n_timesteps`` is
    added (rl-zoo3 needs it).
    """
    task = TASKS[task_id]
    out: list[Entry] = [
        ("n_timesteps", ZOO_STEPS, "project: the budget of sumo-rl-drive train (--steps)")
    ]
    for key, value, source in entries(task_id, algo):
        if key == "action_type":
            note = "the task's action space (relative control)" if value == "discrete" else ""
            out.append(("env_kwargs", [("action_type", value, note)], ""))
        elif key == "policy" and value.startswith("SharedExtractor"):
            out.append((key, f"sumo_rl_drive.algos.{value}", source))
        elif key == "normalize_observations":
            keys = [("norm_obs_keys", ["vector"], "images untouched")] if task.pixels else []
            norm = [("norm_obs", value, source), ("norm_reward", False, "rewards unscaled")]
            out.append(("normalize", norm + keys, ""))
        elif key == "action_noise":
            noise = dict((k, (v, s)) for k, v, s in value)
            out.append(("noise_type", noise["type"][0], noise["type"][1]))
            out.append(("noise_std", noise["sigma"][0], noise["sigma"][1]))
        elif key == "policy_kwargs":
            out.append(_zoo_policy_kwargs(value, task.pixels))
        else:
            out.append((key, value, source))
    return out


def render_zoo(algo: str) -> str:
    """The text of ``train/zoo/<algo>.yml``: every task's hyperparameters, keyed by env id."""
    title, cls, _, _ = ALGORITHMS[algo]
    lines = [
        f"# {title} ({cls}) on the {len(TASKS)} tasks in rl-zoo3's format: env id -> settings.",
        f"# Generated by train/generate.py from the entries of train/<task>/{algo}.yaml: edit the",
        "# script and rerun it, not this file. Keys left out take the defaults of the class.",
        f"# Read by default by: sumo-rl-drive zoo train --algo {algo} --env <task>",
        "# (docs/experiments/zoo.md).",
    ]
    for task_id in TASKS:
        lines.append(f"{ZOO_NAMESPACE}/{task_id}:")
        lines += _lines(zoo_entries(task_id, algo), "  ")
    return "\n".join(lines) + "\n"


def render_zoo_all() -> dict[Path, str]:
    """The rl-zoo3 files' paths (relative to ``train/``) and texts: one per algorithm."""
    return {Path("zoo") / f"{algo}.yml": render_zoo(algo) for algo in ALGORITHMS}


def main(argv: list[str] | None = None) -> int:
    """Write the files, or with ``--check`` report those that differ."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only compare, write nothing")
    parser.add_argument("--out", type=Path, default=HERE, help="folder to write (default: here)")
    args = parser.parse_args(argv)
    stale = []
    files = render_all() | render_zoo_all()
    for rel, text in files.items():
        path = args.out / rel
        if path.is_file() and path.read_text() == text:
            continue
        stale.append(path)
        if not args.check:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
    verb = "differ" if args.check else "written"
    print(f"{len(stale)} of {len(files)} files {verb}")
    if args.check:
        for path in stale:
            print(f"  {path}")
    return 1 if args.check and stale else 0


if __name__ == "__main__":
    sys.exit(main())
