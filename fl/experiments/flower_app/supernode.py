"""``flower-supernode`` with shorter idle waits: Flower's own SuperNode, run as it is.

Flower 1.42's SuperNode loop (``start_client_internal`` in
``flwr/supernode/start_client_internal.py``) asks the SuperLink for one message at a time;
when there is none it sleeps 3 s, and while its ClientApp works it looks for the reply every
0.5 s. Neither is configurable (no flag, no environment variable; upstream's main is the
same). Between two rounds a node always finds nothing once: it asks right after pushing
its reply, before the ServerApp can have made the next round's task out of that reply, so
each round's task waited up to 3 s for the node to wake up. This launcher runs Flower's
``flower-supernode`` entry point with that module's waits capped at
``FLTP_SUPERNODE_POLL_INTERVAL`` seconds (default 0.1): one cheap pull request per node per
interval while idle. The arguments are ``flower-supernode``'s::

    python -m fltp.fl.experiments.flower_app.supernode --insecure --superlink 127.0.0.1:9093 --port 9094 \\
        --isolation process --node-config 'partition-id=0 synthetic-scenes=4'

Relies on flwr 1.42's module layout (the package pins ``flwr<1.43``).
"""

from __future__ import annotations

import os
import sys
import time
from typing import Any

#: seconds a SuperNode waits at most before asking again (Flower's own: 3 s idle, 0.5 s for a reply)
POLL_INTERVAL = 0.1


class CappedTime:
    """The ``time`` module as the SuperNode loop sees it, with every sleep capped at ``cap``."""

    def __init__(self, cap: float) -> None:
        self.cap = cap

    def __getattr__(self, name: str) -> Any:
        return getattr(time, name)

    def sleep(self, seconds: float) -> None:
        time.sleep(min(seconds, self.cap))


def poll_interval() -> float:
    """The cap from ``FLTP_SUPERNODE_POLL_INTERVAL``; a bad value stops with the fix."""
    raw = os.environ.get("FLTP_SUPERNODE_POLL_INTERVAL", str(POLL_INTERVAL))
    try:
        value = float(raw)
    except ValueError:
        value = -1.0
    if not 0 < value <= 3:
        raise SystemExit(f"FLTP_SUPERNODE_POLL_INTERVAL={raw!r}: give seconds in (0, 3], e.g. 0.1")
    return value


def main() -> None:
    cap = poll_interval()
    from flwr.supernode import start_client_internal as loop
    from flwr.supernode.cli import flower_supernode

    loop.time = CappedTime(cap)  # type: ignore[assignment]  # the one part swapped in
    sys.argv[0] = "flower-supernode"
    flower_supernode()


if __name__ == "__main__":
    main()
