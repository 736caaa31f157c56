"""Runtimes move messages between the server and the clients; they decide nothing."""

from .base import Runtime
from .inprocess import InProcessRuntime, call_client

__all__ = ["InProcessRuntime", "Runtime", "call_client"]
