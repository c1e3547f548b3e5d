"""train_precision / bf16_supported: a NatureCNN trains under bfloat16 autocast with finite
float32 gradients; float32 is a no-op; an unsupported CPU is refused with a clear error."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from stable_baselines3.common.torch_layers import NatureCNN

from sumo_rl_drive.algos.common import precision
from sumo_rl_drive.algos.common.precision import (
    bf16_supported,
    cpu_flags,
    train_precision,
)
from sumo_rl_drive.errors import ConfigError


def forward_backward(cnn: NatureCNN) -> th.Tensor:
    images = th.rand(4, 1, 84, 84, generator=th.Generator().manual_seed(0))
    out = cnn(images)
    out.float().pow(2).mean().backward()
    return out


def nature_cnn() -> NatureCNN:
    th.manual_seed(0)
    return NatureCNN(spaces.Box(0, 255, (1, 84, 84), np.uint8), features_dim=32)


@pytest.fixture
def supported(monkeypatch: pytest.MonkeyPatch) -> None:
    """Run the bfloat16 path on any CPU (autocast works everywhere, just slowly without the
    native instructions)."""
    monkeypatch.setattr(precision, "bf16_supported", lambda: True)


@pytest.mark.usefixtures("supported")
def test_nature_cnn_trains_under_bfloat16() -> None:
    cnn = nature_cnn()
    with train_precision("bfloat16"):
        assert th.is_autocast_enabled("cpu")
        out = forward_backward(cnn)
    assert not th.is_autocast_enabled("cpu")
    assert out.dtype == th.bfloat16
    for p in cnn.parameters():
        assert p.dtype == th.float32 and p.grad is not None and p.grad.dtype == th.float32
        assert th.isfinite(p.grad).all()
    assert any(p.grad.abs().sum() > 0 for p in cnn.parameters() if p.grad is not None)


def test_float32_is_a_no_op() -> None:
    reference = nature_cnn()
    out_ref = forward_backward(reference)
    cnn = nature_cnn()
    with train_precision("float32"):
        assert not th.is_autocast_enabled("cpu")
        out = forward_backward(cnn)
    assert out.dtype == th.float32 and out.equal(out_ref)
    for p, q in zip(cnn.parameters(), reference.parameters(), strict=True):
        assert p.grad is not None and q.grad is not None and p.grad.equal(q.grad)


def test_unsupported_cpu_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(precision, "bf16_supported", lambda: False)
    with pytest.raises(ConfigError, match="avx512_bf16 or amx_bf16"):
        with train_precision("bfloat16"):
            pass
    with train_precision("float32"):  # float32 still works
        pass


def test_unknown_mode() -> None:
    with pytest.raises(ConfigError, match="float16"):
        with train_precision("float16"):  # type: ignore[arg-type]
            pass


def test_cpu_flags_and_support(tmp_path: Path) -> None:
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nflags\t\t: fpu sse2 avx2 avx512_bf16\n\nflags : amx_tile\n")
    assert cpu_flags(info) == {"fpu", "sse2", "avx2", "avx512_bf16", "amx_tile"}
    assert cpu_flags(tmp_path / "missing") == frozenset()
    here = cpu_flags()
    assert isinstance(bf16_supported(), bool)
    if not here & {"avx512_bf16", "amx_bf16"}:
        assert not bf16_supported()


@pytest.mark.skipif(not bf16_supported(), reason="no native bfloat16 on this CPU")
def test_native_bfloat16_here() -> None:
    cnn = nature_cnn()
    with train_precision("bfloat16"):
        out = forward_backward(cnn)
    assert out.dtype == th.bfloat16
    assert all(p.grad is not None and th.isfinite(p.grad).all() for p in cnn.parameters())
