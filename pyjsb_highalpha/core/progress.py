"""Where progress lines go.

:data:`STDERR` forwards to whatever ``sys.stderr`` is *when written to*, so a
default argument ``stream=STDERR`` follows later redirections (pytest's
capture, a GUI) instead of keeping the stream of import time.
"""
from __future__ import annotations

import sys

__all__ = ["STDERR"]


class _CurrentStderr:
    def write(self, text):
        return sys.stderr.write(text)

    def flush(self):
        sys.stderr.flush()

    def isatty(self):
        return sys.stderr.isatty()

    def __repr__(self):
        return "<current sys.stderr>"


#: a stream that is always the current ``sys.stderr``
STDERR = _CurrentStderr()
