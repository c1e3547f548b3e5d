"""Optional numba compilation of the few hot loops over plain floats.

numba is a dependency, but every compiled function has a pure-Python or numpy twin that gives
the same results (tested), so a missing numba, or ``SUMO_RL_DRIVE_JIT=0``, changes speed only.
Compilation happens at the first call, never at import, and is cached on disk by numba
(``cache=True``): later processes load the machine code in a fraction of a second.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import Any, cast

ENV_VAR = "SUMO_RL_DRIVE_JIT"


def jit_enabled() -> bool:
    """Whether compiled versions are used: numba importable and ``SUMO_RL_DRIVE_JIT`` not 0."""
    if os.environ.get(ENV_VAR, "1") == "0":
        return False
    try:
        import numba  # noqa: F401
    except ImportError:
        return False
    return True


def njit(fn: Callable[..., Any]) -> Callable[..., Any] | None:
    """``fn`` compiled in numba's nopython mode (no fast-math, cached on disk), or None when
    :func:`jit_enabled` is false."""
    if not jit_enabled():
        return None
    import numba

    return cast(Callable[..., Any], numba.njit(cache=True, fastmath=False)(fn))
