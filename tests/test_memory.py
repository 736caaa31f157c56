"""fltp's process settings for CPU memory: freed tensor memory is reused, not faulted in again."""

from __future__ import annotations

import os
import platform
import subprocess
import sys

import pytest
from fltp.model.memory import CPU_MEMORY_ENV, cpu_memory_env

# Page faults while a loop allocates and frees tensors of 17-19 MB, as a training step's
# activations do, counted in the loop's second pass (the first one grows the heap).
_FAULTS_PROBE = """
import resource, sys, torch
if sys.argv[1] == "apply":
    from fltp.model.memory import apply_cpu_memory_settings
    apply_cpu_memory_settings()
torch.set_num_threads(1)
sizes = [(4400 + 37 * (i % 7)) * 1024 for i in range(40)]
for n in sizes:
    torch.empty(n).fill_(1.0)
start = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
for n in sizes:
    torch.empty(n).fill_(1.0)
print((resource.getrusage(resource.RUSAGE_SELF).ru_minflt - start) / len(sizes))
"""


def _faults_per_tensor(env: dict[str, str], mode: str = "env", tries: int = 1) -> float:
    """The fewest faults a tensor over ``tries`` probes: the kernel's own work (huge-page
    compaction, other processes' memory) sometimes faults a probe's pages in again; whether
    the allocator can reuse freed memory is what the least-disturbed probe shows."""
    runs = []
    for _ in range(tries):
        out = subprocess.run([sys.executable, "-c", _FAULTS_PROBE, mode], env=env, capture_output=True, text=True,
                             check=True)
        runs.append(float(out.stdout.strip()))
    return min(runs)


@pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="the settings are glibc's allocator's")
def test_the_allocator_settings_reuse_freed_tensors_in_this_process_and_in_children():
    plain = {k: v for k, v in os.environ.items() if k not in CPU_MEMORY_ENV}
    huge_pages_only = {k: v for k, v in cpu_memory_env(plain).items() if not k.startswith("MALLOC_")}
    without = _faults_per_tensor(huge_pages_only)
    if without < 2:
        pytest.skip(f"this allocator reuses freed tensors without the settings ({without:.1f} page faults a tensor)")
    # a tensor then costs a few page faults at most, against a whole tensor's worth without
    assert _faults_per_tensor(cpu_memory_env(plain), tries=3) < without / 10  # a child started with the settings
    assert _faults_per_tensor(plain, "apply", tries=3) < without / 10  # set in a running process (glibc read none at start)


def test_cpu_memory_env_keeps_the_users_allocator_values():
    env = cpu_memory_env({"MALLOC_TRIM_THRESHOLD_": "0"})
    assert env["MALLOC_TRIM_THRESHOLD_"] == "0"
    assert int(env["MALLOC_MMAP_THRESHOLD_"]) == 32 << 20
