"""One seed per episode, from which SUMO's ``--seed`` and every random stream of ours derive."""

from __future__ import annotations

import zlib

import numpy as np

from sumo_rl_drive.errors import ConfigError


class EpisodeSeeds:
    """Derives independent, named random streams from one episode seed.

    Each component draws from its own stream (``rng("traffic")``, ``rng("front.ego")``), so a
    change in how often one component draws never shifts another's numbers.
    """

    def __init__(self, seed: int) -> None:
        if not isinstance(seed, int | np.integer) or seed < 0:
            raise ConfigError(f"seed must be a non-negative integer, got {seed!r}")
        self.seed = int(seed)
        self._root = np.random.SeedSequence(self.seed)
        # SUMO takes a 32-bit signed seed
        self.sumo_seed = int(self._root.generate_state(1, dtype=np.uint32)[0] % (2**31 - 1))

    def rng(self, name: str) -> np.random.Generator:
        """The random stream called ``name`` of this episode."""
        return np.random.default_rng([self.seed, zlib.crc32(name.encode())])

    def next_seed(self) -> int:
        """The seed of the following episode when reset is called without one."""
        return int(np.random.default_rng([self.seed, 0x5EED]).integers(2**31 - 1))
