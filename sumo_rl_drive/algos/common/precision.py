"""bfloat16 autocast on the CPU: a lever for the convolutions of the pixel policies.

On a CPU with native bfloat16 instructions (AVX512-BF16, or AMX on Intel Sapphire Rapids and
later) oneDNN runs the convolutions and matrix products of a NatureCNN in bfloat16 under
``torch.autocast("cpu", dtype=torch.bfloat16)``, with the weights, the optimiser state and the
losses kept in float32. Elsewhere autocast still works but emulates bfloat16 and is slower
than float32, so :func:`train_precision` refuses it there.
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Iterator
from pathlib import Path
from typing import Literal, TypeAlias

import torch as th

from sumo_rl_drive.errors import ConfigError

Precision: TypeAlias = Literal["float32", "bfloat16"]
PRECISIONS: tuple[Precision, ...] = ("float32", "bfloat16")
"""The training precisions, by the name :func:`train_precision` takes."""

BF16_CPU_FLAGS: tuple[str, ...] = ("avx512_bf16", "amx_bf16")
"""``/proc/cpuinfo`` flags of native bfloat16 arithmetic (either suffices)."""


def cpu_flags(cpuinfo: str | Path = "/proc/cpuinfo") -> frozenset[str]:
    """The CPU feature flags listed in ``cpuinfo`` (empty where it cannot be read: not Linux)."""
    try:
        text = Path(cpuinfo).read_text()
    except OSError:
        return frozenset()
    flags: set[str] = set()
    for line in text.splitlines():
        name, sep, value = line.partition(":")
        if sep and name.strip() in ("flags", "Features"):
            flags.update(value.split())
    return frozenset(flags)


def _autocast_works() -> bool:
    """Whether a convolution and a matrix product run under CPU bfloat16 autocast."""
    try:
        with th.autocast("cpu", dtype=th.bfloat16):
            x = th.ones(1, 1, 8, 8)
            y = th.nn.functional.conv2d(x, th.ones(1, 1, 3, 3))
            z = y.flatten(1) @ th.ones(36, 2)
        return bool(z.dtype == th.bfloat16 and th.isfinite(z.float()).all())
    except (RuntimeError, TypeError, ValueError):
        return False


@functools.cache
def bf16_supported() -> bool:
    """Whether bfloat16 training pays off here: CPU autocast with bfloat16 works and the CPU
    has native bfloat16 arithmetic (``avx512_bf16`` or ``amx_bf16`` in ``/proc/cpuinfo``).

    False on a CPU without them (and where ``/proc/cpuinfo`` does not exist). Cached.
    """
    return bool(cpu_flags() & set(BF16_CPU_FLAGS)) and _autocast_works()


@contextlib.contextmanager
def train_precision(mode: Precision) -> Iterator[None]:
    """Run the enclosed forward passes (and so the backward passes) in ``mode``.

    ``"float32"`` does nothing. ``"bfloat16"`` enters ``torch.autocast("cpu",
    dtype=torch.bfloat16)``: convolutions and matrix products compute in bfloat16, the
    parameters and their gradients stay float32. Compute the loss from float32 values (e.g.
    ``.float()`` on the network outputs) for an accurate reduction.

    Raises:
        ConfigError: for an unknown ``mode``, or ``"bfloat16"`` where :func:`bf16_supported`
            is False.
    """
    if mode not in PRECISIONS:
        raise ConfigError(f"unknown training precision {mode!r}; choose one of {PRECISIONS}")
    if mode == "float32":
        yield
        return
    if not bf16_supported():
        raise ConfigError(
            "bfloat16 training needs CPU autocast and a CPU with native bfloat16 "
            f"({' or '.join(BF16_CPU_FLAGS)} in /proc/cpuinfo), which this machine lacks: "
            "use float32"
        )
    with th.autocast("cpu", dtype=th.bfloat16):
        yield
