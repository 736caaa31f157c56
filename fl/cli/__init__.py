"""The ``fltp`` command line: thin entry points over :mod:`fltp.fl.experiments`."""

from .main import main

__all__ = ["main"]
