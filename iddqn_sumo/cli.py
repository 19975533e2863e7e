"""Shared command-line plumbing: one-line errors, non-zero exits, ``--debug`` for tracebacks."""

from __future__ import annotations

import argparse
import sys
import traceback
from collections.abc import Callable

from .errors import IddqnSumoError


def run_cli(
    parser: argparse.ArgumentParser,
    command: Callable[[argparse.Namespace], int],
    argv: list[str] | None = None,
) -> int:
    """Parse ``argv`` and run ``command``; bad input becomes one line on stderr and exit code 2."""
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        return int(command(args))
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except (IddqnSumoError, ValueError, FileNotFoundError, PermissionError) as e:
        if getattr(args, "debug", False):
            traceback.print_exc()
        msg = str(e).splitlines()[0] if str(e) else type(e).__name__
        print(f"error: {msg}", file=sys.stderr)
        return 2
