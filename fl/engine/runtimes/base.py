"""What a runtime is: something that delivers tasks to clients and brings back replies.

A runtime decides nothing: the server (``fltp.fl.engine.server``) builds the tasks from the
strategy's choices, the runtime runs them wherever the clients are, and yields exactly one
reply or :class:`~fltp.fl.engine.messages.Failure` per task, in task order.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from typing import Protocol, runtime_checkable

from ..clients import ClientData
from ..messages import Failure, QueryReply, QueryTask, TrainReply, TrainTask
from ..types import StateDict


@runtime_checkable
class Runtime(Protocol):
    def query(
        self, weights: StateDict, tasks: Sequence[QueryTask], clients: Mapping[str, ClientData]
    ) -> Iterator[QueryReply | Failure]:
        """Deliver value queries; one reply or failure per task, in order."""
        ...

    def train(
        self, weights: StateDict, tasks: Sequence[TrainTask], clients: Mapping[str, ClientData]
    ) -> Iterator[TrainReply | Failure]:
        """Deliver train tasks; one reply or failure per task, in order."""
        ...

    def close(self) -> None: ...
