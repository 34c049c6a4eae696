"""The one exception type havmj raises for bad input.

Every message is a single line that names the offending field and its value, so the CLI can print
it as ``havmj: error: <message>`` and exit non-zero without a traceback.
"""

from __future__ import annotations


class HavmjError(ValueError):
    """Bad input: a malformed file, an unknown name, an impossible value or range."""

    def __init__(self, message: str) -> None:
        super().__init__(" ".join(str(message).split()))
