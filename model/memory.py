"""Process settings for the memory of torch's CPU tensors.

A HiVT training step allocates and frees many large activations of varying sizes. With
glibc's allocator they fragment the heap: the resident size grows to about twice the
memory the live tensors need. PyTorch's ``THP_MEM_ALLOC_ENABLE=1`` allocates tensors of
2 MB and more on 2 MB boundaries backed by transparent huge pages, which here cuts the peak
resident size of a HiVT-64 training step by about 150 MB and speeds it up by about 2%
(docs/benchmarks.md).

torch reads the setting once, at its first CPU tensor allocation, so it must be in the
environment before any tensor exists. The ``fltp`` command sets it first thing; worker
processes inherit it. Scripts that use fltp as a library can call
:func:`apply_cpu_memory_settings` before they create tensors, or export the variable.
A value the user already set is left alone (``THP_MEM_ALLOC_ENABLE=0`` turns it off).

bf16 matrix products run on oneDNN, which compiles a kernel for each new matrix shape and
keeps it in two caches of 1,024 entries each (oneDNN's own and ideep's), about 0.6 MB an
entry whatever the shape's size. HiVT's shapes change with every batch (some 150 new ones a
training step), so by default bf16 training grows by up to about 1 GB of kernels that are
never used again (with 20 batches, 1,988 MB peak against fp32's 931). fltp caps both caches
at 64 entries (about 40 MB), which still serves the repeats within one step: replaying one
step's products through a 64-entry LRU misses 186 times where unbounded misses 153. fp32
products run on MKL and are unaffected. (ideep crashes with a capacity of 0: set at least 1.)

glibc serves allocations above a threshold with fresh ``mmap`` pages and returns the free
top of its heap to the system beyond another, so every large activation of every step used
to arrive as new pages that the kernel faults in and zeroes: allocating an 18 MB tensor
took longer than filling it. fltp serves tensors of up to 32 MiB (glibc's largest
threshold) from the heap and keeps up to 1 GiB of its free top (``MALLOC_MMAP_THRESHOLD_``,
``MALLOC_TRIM_THRESHOLD_``), so freed activations are reused and a training step runs
faster at the same peak resident size (docs/performance.md); the process keeps its peak
memory until it exits. glibc reads these at process start, so
:func:`apply_cpu_memory_settings` also sets them in this process with ``mallopt``.
"""

from __future__ import annotations

import ctypes
import os
import platform
from collections.abc import Mapping, MutableMapping

CPU_MEMORY_ENV: Mapping[str, str] = {
    "THP_MEM_ALLOC_ENABLE": "1",
    "ONEDNN_PRIMITIVE_CACHE_CAPACITY": "64",
    "LRU_CACHE_CAPACITY": "64",
    "MALLOC_MMAP_THRESHOLD_": str(32 << 20),
    "MALLOC_TRIM_THRESHOLD_": str(1 << 30),
}
#: glibc's ``mallopt`` parameter of each allocator variable
_MALLOPT_PARAMS: Mapping[str, int] = {"MALLOC_TRIM_THRESHOLD_": -1, "MALLOC_MMAP_THRESHOLD_": -3}


def cpu_memory_env(base: Mapping[str, str] | None = None) -> dict[str, str]:
    """``base`` (default: this process's environment) with fltp's settings where it has none,
    for starting a child process."""
    env = dict(os.environ if base is None else base)
    for key, value in CPU_MEMORY_ENV.items():
        env.setdefault(key, value)
    return env


def apply_cpu_memory_settings(environ: MutableMapping[str, str] | None = None) -> None:
    """Add fltp's settings to this process's environment where it has none; children inherit
    them. In this process torch's take effect only if no CPU tensor has been allocated yet,
    the allocator's at once."""
    target = os.environ if environ is None else environ
    for key, value in CPU_MEMORY_ENV.items():
        target.setdefault(key, value)
    if environ is None:
        _set_allocator(os.environ)


def _set_allocator(environ: Mapping[str, str]) -> None:
    """Give this process's glibc allocator the thresholds in ``environ`` (which it read only
    at start); values that are not whole numbers are ignored, as glibc ignores them."""
    if platform.system() != "Linux" or platform.libc_ver()[0] != "glibc":
        return
    mallopt = getattr(ctypes.CDLL(None), "mallopt", None)
    if mallopt is None:
        return
    for key, param in _MALLOPT_PARAMS.items():
        value = environ.get(key, "")
        if value.isdigit() and int(value) < 2**31:
            mallopt(param, int(value))
