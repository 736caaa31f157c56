"""The project's error type: an expected failure whose message names the file or key and the fix.

``fltp`` prints these as one line (``fltp: error: ...``, exit code 2) instead of a traceback;
library callers can catch the one type.
"""

from __future__ import annotations


class FltpError(Exception):
    """An expected failure: bad input, a refused operation or an unusable file."""
