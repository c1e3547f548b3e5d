"""The root of the project's exceptions.

Every exception the project raises on purpose derives from :class:`SumoRlDriveError` and keeps a
builtin base (``ValueError``, ``RuntimeError``, ``KeyError``, ``FileNotFoundError``) so that
``except ValueError`` clauses written before the root existed keep working. The command line
prints a ``SumoRlDriveError`` as one line (exit code 2); anything else is a bug and shows its
traceback. The tree is listed in docs/errors.md.

This module imports nothing of the project, so every layer can import it.
"""

from __future__ import annotations


class SumoRlDriveError(Exception):
    """Base class of every error the project raises on purpose (bad input, a failed run)."""


class ConfigError(SumoRlDriveError, ValueError):
    """An argument, option or setting that is not acceptable (the message says which and why)."""


def one_line(exc: BaseException) -> str:
    """The message of ``exc`` on one line (as the command line prints it): the lines of a
    multi-line message (a scenario file's list of problems) joined with "; ", or with a space
    after a line that ends in ":"."""
    text = ""
    for line in (part.strip() for part in str(exc).splitlines()):
        if line:
            text += ("" if not text else " " if text.endswith(":") else "; ") + line
    return text


__all__ = ["ConfigError", "SumoRlDriveError", "one_line"]
