"""The project's error type: an expected failure whose message names the file or key and the fix.

``fltp`` prints these as one line (``fltp: error: ...``, exit code 2) instead of a traceback;
library callers can catch the one type.
"""

from __future__ import annotations

from collections.abc import Iterable


class FltpError(Exception):
    """An expected failure: bad input, a refused operation or an unusable file."""


class MissingExtraError(FltpError):
    """An optional part of fltp is not installed; the message names the setting that needs it
    and the install command."""


def require_extra(module: str, extra: str, needed_by: str) -> None:
    """Import ``module`` or fail in one line: ``needed_by`` (a setting or an option) needs
    ``pip install 'fltp[extra]'``. Called before anything is written, so a refusal leaves no trace."""
    import importlib.util

    try:
        found = importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        found = False
    if not found:
        raise MissingExtraError(f"{needed_by} needs {module.split('.')[0]}, which is not installed: "
                                f"pip install 'fltp[{extra}]'")


def did_you_mean(word: str, valid: Iterable[str]) -> str:
    """``"; did you mean 'X'?"`` for the closest of ``valid`` to a misspelt ``word``, or ""."""
    import difflib

    near = difflib.get_close_matches(word, list(valid), n=1)
    return f"; did you mean {near[0]!r}?" if near else ""
