"""What writes fixtures and docs, not the library: numba's kernels compiled ahead of time
(:mod:`.warmup`), rollout fingerprints for the determinism fixtures (:mod:`.fingerprint`) and
the docs' example pictures (:mod:`.doc_pictures`). Each runs as ``python -m``."""
