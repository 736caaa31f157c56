"""fltp's process settings for CPU memory: freed tensor memory is reused, not faulted in again."""

from __future__ import annotations

import os
import platform
import subprocess
import sys

import pytest
from fltp.model.memory import CPU_MEMORY_ENV, cpu_memory_env

# Where glibc puts an 18 MB tensor (a training step's activations are 17-19 MB) and what it
# keeps once the tensor is freed, from its own counters (mallinfo2): bytes in mmapped chunks
# while the tensor lives, free bytes kept in the heap after it is freed.
_ALLOCATOR_PROBE = """
import ctypes, sys, torch
class Info(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks",
                                                "fsmblks", "uordblks", "fordblks", "keepcost")]
libc = ctypes.CDLL(None)
libc.mallinfo2.restype = Info
if sys.argv[1] == "apply":
    from fltp.model.memory import apply_cpu_memory_settings
    apply_cpu_memory_settings()
tensor = torch.empty(4400 * 1024).fill_(1.0)
mapped = libc.mallinfo2().hblkhd
del tensor
print(mapped, libc.mallinfo2().fordblks)
"""
TENSOR_BYTES = 4400 * 1024 * 4


def _placement(env: dict[str, str], mode: str = "env") -> tuple[int, int]:
    """(bytes in mmapped chunks while the tensor lives, free bytes the heap keeps after)."""
    out = subprocess.run([sys.executable, "-c", _ALLOCATOR_PROBE, mode], env=env, capture_output=True, text=True,
                         check=True)
    mapped, kept = out.stdout.split()
    return int(mapped), int(kept)


@pytest.mark.skipif(platform.libc_ver()[0] != "glibc" or tuple(map(int, platform.libc_ver()[1].split(".")[:2])) < (2, 33),
                    reason="the settings are glibc's allocator's (mallinfo2 since glibc 2.33)")
def test_the_allocator_settings_keep_freed_tensors_in_the_heap_in_this_process_and_in_children():
    plain = {k: v for k, v in os.environ.items() if k not in CPU_MEMORY_ENV}
    # glibc's defaults: an 18 MB tensor is a fresh mmap, unmapped again when freed
    mapped, _ = _placement(plain)
    assert mapped >= TENSOR_BYTES
    # with the settings it comes from the heap, which keeps it for the next tensor when freed:
    # in a child started with them, and set in a running process (glibc read none at start)
    for env, mode in ((cpu_memory_env(plain), "env"), (plain, "apply")):
        mapped, kept = _placement(env, mode)
        assert mapped < TENSOR_BYTES <= kept, (mode, mapped, kept)


def test_cpu_memory_env_keeps_the_users_allocator_values():
    env = cpu_memory_env({"MALLOC_TRIM_THRESHOLD_": "0"})
    assert env["MALLOC_TRIM_THRESHOLD_"] == "0"
    assert int(env["MALLOC_MMAP_THRESHOLD_"]) == 32 << 20
