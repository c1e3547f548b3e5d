"""Torch's CPU threads for a block of code."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import torch as th


@contextmanager
def torch_threads(n: int | None) -> Iterator[None]:
    """Torch on ``n`` intra-op threads inside the block (``None``: as it is), restored after.

    Timings and evaluations that must repeat name their thread count: a kernel's sums may be
    ordered differently on another number of threads, so its results may differ in the last
    bits."""
    before = th.get_num_threads()
    if n is not None:
        th.set_num_threads(n)
    try:
        yield
    finally:
        th.set_num_threads(before)


__all__ = ["torch_threads"]
