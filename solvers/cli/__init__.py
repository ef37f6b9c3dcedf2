"""``advcoord`` command line: the HTTP API's operations from a shell.

Exit status: 0 done, 2 bad input (the message names the argument), 3 a MILP asked for
explicitly (or a protection search) did not prove its answer (NOT PROVEN), 1 a sweep or
job that did not finish (failed or cancelled).

Start-up is quick: the parser (:mod:`solvers.cli.parser`) imports no solver, and each
command loads the modules it needs when it runs.
"""

from __future__ import annotations

import json
import os
import sys
from importlib import import_module

from ..errors import InvalidInput
from .exits import EXIT_INVALID, EXIT_NOT_PROVEN
from .parser import build_parser

__all__ = ["main", "build_parser", "EXIT_INVALID", "EXIT_NOT_PROVEN"]

# command → (module of solvers.cli, function): imported only for the command that runs
_HANDLERS = {
    "worst-case": ("commands", "worst_case_command"),
    "saturation": ("commands", "saturation_command"),
    "curve": ("commands", "curve_command"),
    "realize": ("commands", "realize_command"),
    "validate": ("commands", "validate_command"),
    "simulate": ("simulation", "simulate_command"),
    "table1": ("simulation", "table1_command"),
    "figure": ("simulation", "figure_command"),
    "protect": ("protect", "protect_command"),
    "uninformed": ("uninformed", "uninformed_command"),
    "compare": ("compare", "compare_command"),
    "sweep": ("sweep", "sweep_command"),
    "jobs": ("sweep", "jobs_command"),
}


def main(argv: list[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as stop:  # --help, --version (0) or a parse error (2, already printed)
        return int(stop.code or 0)
    try:
        module, name = _HANDLERS[args.command]
        return getattr(import_module(f".{module}", __package__), name)(args) or 0
    except BrokenPipeError:  # `advcoord ... | head` closed the pipe: stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # Python would flush to the closed pipe at exit
        return 0
    except InvalidInput as err:
        print(f"advcoord: error: {err}", file=sys.stderr)
        return EXIT_INVALID
    except (OSError, json.JSONDecodeError) as err:
        print(f"advcoord: error: {err}", file=sys.stderr)
        return EXIT_INVALID


if __name__ == "__main__":
    sys.exit(main())
