"""How every benchmark script hands over its result: printed, and written as JSON (atomically,
folders made) where asked, so that an interrupted benchmark never leaves half a file."""

from __future__ import annotations

import json
import os
from typing import Any


def publish(result: Any, path: str | os.PathLike[str] | None, indent: int = 2) -> None:
    """Print ``result`` as JSON and, given ``path``, write it there."""
    from fltp.model import atomic_write_text

    text = json.dumps(result, indent=indent)
    print(text)
    if path:
        atomic_write_text(path, text + "\n")
