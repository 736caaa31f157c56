"""How every benchmark script hands over its result: printed, and written as JSON (atomically,
folders made) where asked, so that an interrupted benchmark never leaves half a file."""

from __future__ import annotations

import json
import os
from datetime import datetime, timezone
from typing import Any


def publish(result: Any, path: str | os.PathLike[str] | None, indent: int = 2) -> None:
    """Print ``result`` as JSON and, given ``path``, write it there; a result without a
    ``cpu`` gets this machine's CPU model and bf16 units (docs/benchmarks.md groups figures
    by the two), and one without ``measured`` the time (the latest per group is shown)."""
    from fltp.fl.experiments.run_dir import cpu_model
    from fltp.model import atomic_write_text
    from fltp.model.precision import bf16_cpu_units

    if isinstance(result, dict) and "cpu" not in result:
        result = {"cpu": cpu_model(), "cpu_bf16_flags": bf16_cpu_units(), **result}
    if isinstance(result, dict) and "measured" not in result:
        result = {"measured": datetime.now(timezone.utc).isoformat(timespec="seconds"), **result}
    text = json.dumps(result, indent=indent)
    print(text)
    if path:
        atomic_write_text(path, text + "\n")
