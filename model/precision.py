"""Mixed precision: bf16 autocast on CPUs, AMP (bf16, or fp16 with a gradient scaler) on
CUDA; weights, optimiser state, softmaxes, layer norms' statistics, losses and metrics stay
fp32.

HiVT's memory-light blocks are ``torch.autograd.Function``s whose backward passes recompute
part of the forward. Autograd runs a backward outside the autocast region the forward ran
in, so each of them captures the autocast state in its forward (:func:`capture`) and
re-enters it in its backward (:func:`restored`); the recomputed activations then have the
forward's dtypes.
"""

from __future__ import annotations

import contextlib
import warnings
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache

import torch

from .errors import FltpError

PRECISIONS = ("fp32", "bf16", "fp16", "auto")
#: the CPU flags of units that run bf16 matrix multiplications fast
BF16_CPU_FLAGS = ("amx_bf16", "avx512_bf16")
_DTYPES = {"bf16": torch.bfloat16, "fp16": torch.float16}


class PrecisionError(FltpError, ValueError):
    """A precision this device cannot run."""


@lru_cache(maxsize=1)
def cpu_flags() -> frozenset[str]:
    """The CPU's feature flags (from /proc/cpuinfo; empty where it is not readable)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    return frozenset(line.split(":", 1)[1].split())
    except OSError:
        pass
    return frozenset()


def bf16_cpu_units() -> list[str]:
    """Which of :data:`BF16_CPU_FLAGS` this CPU reports (empty: bf16 would run emulated)."""
    return [f for f in BF16_CPU_FLAGS if f in cpu_flags()]


_NO_BF16_UNITS = f"no {' or '.join(BF16_CPU_FLAGS)}"


@dataclass(frozen=True)
class Precision:
    """The precision a run uses, and why."""

    name: str  # fp32 | bf16 | fp16
    requested: str
    reason: str


def resolve_precision(requested: str, device: str | torch.device = "cpu") -> Precision:
    """``auto``: bf16 on a CUDA device that supports it, else fp32. fp16 needs CUDA (CPUs
    have no fast fp16 matmuls). ``bf16`` on a CPU without bf16 units runs, with a warning
    that it is emulated there.

    On CPUs ``auto`` stays fp32 even where the CPU reports AMX-BF16 or AVX512-BF16: there
    oneDNN builds a kernel for every new matrix shape, and HiVT's shapes (agents, edges)
    change with every batch, so bf16 training measured slower than fp32 on such a CPU
    (docs/benchmarks.md); ``bf16`` can still be asked for."""
    if requested not in PRECISIONS:
        raise PrecisionError(f"precision {requested!r} is not one of {', '.join(PRECISIONS)}")
    kind = torch.device(device).type
    if requested == "auto":
        if kind == "cuda":
            ok = torch.cuda.is_available() and torch.cuda.is_bf16_supported()
            return Precision("bf16" if ok else "fp32", requested,
                             "the CUDA device supports bf16" if ok else "the CUDA device lacks bf16")
        found = bf16_cpu_units()
        if found:
            return Precision("fp32", requested, f"the CPU reports {', '.join(found)}, but bf16 training with HiVT's "
                             "varying batch shapes measured slower than fp32 on such CPUs")
        return Precision("fp32", requested, f"{_NO_BF16_UNITS} on this CPU")
    if requested == "fp16" and kind != "cuda":
        raise PrecisionError(f"precision 'fp16' needs a CUDA device (got {kind}); use 'bf16' on a CPU")
    if requested == "bf16" and kind == "cpu" and not bf16_cpu_units():
        reason = (f"requested, but this CPU has {_NO_BF16_UNITS}: bf16 runs emulated, about "
                  "10x slower than fp32 on an AVX2 CPU (precision = \"auto\" picks fp32 here)")
        warnings.warn(f"precision 'bf16': {reason}", stacklevel=2)
        return Precision(requested, requested, reason)
    return Precision(requested, requested, "requested")


def autocast(device: str | torch.device, precision: str | Precision) -> contextlib.AbstractContextManager:
    """The autocast region of a forward pass (a no-op for fp32)."""
    name = precision.name if isinstance(precision, Precision) else precision
    if name == "fp32":
        return contextlib.nullcontext()
    return torch.autocast(torch.device(device).type, dtype=_DTYPES[name])


def grad_scaler(device: str | torch.device, precision: str | Precision) -> torch.amp.GradScaler | None:
    """A gradient scaler where fp16 needs one (CUDA); None elsewhere."""
    name = precision.name if isinstance(precision, Precision) else precision
    kind = torch.device(device).type
    return torch.amp.GradScaler(kind) if name == "fp16" and kind == "cuda" else None


def accumulation_dtype(dtype: torch.dtype) -> torch.dtype:
    """The dtype to sum many terms of ``dtype`` in: fp32 for the half types, else ``dtype``."""
    return torch.float32 if dtype in (torch.bfloat16, torch.float16) else dtype


def at_least_fp32(t: torch.Tensor) -> torch.Tensor:
    """``t`` in fp32 if it is in a half type (softmaxes and long sums), else as it is (fp64
    stays fp64 for gradient checks)."""
    return t.float() if t.dtype in (torch.bfloat16, torch.float16) else t


def suspended() -> contextlib.AbstractContextManager:
    """A region without autocast (CPU and CUDA), for work that must keep its inputs' dtypes."""
    stack = contextlib.ExitStack()
    for kind in ("cpu", "cuda"):
        stack.enter_context(torch.autocast(kind, enabled=False))
    return stack


AutocastState = tuple[tuple[str, bool, torch.dtype], ...]


def capture() -> AutocastState:
    """The autocast state of the CPU and CUDA, to re-enter in a backward pass."""
    return tuple((kind, torch.is_autocast_enabled(kind), torch.get_autocast_dtype(kind)) for kind in ("cpu", "cuda"))


@contextlib.contextmanager
def restored(state: AutocastState) -> Iterator[None]:
    """Re-enter the autocast state :func:`capture` saw."""
    with contextlib.ExitStack() as stack:
        for kind, enabled, dtype in state:
            if enabled:
                stack.enter_context(torch.autocast(kind, dtype=dtype))
        yield
