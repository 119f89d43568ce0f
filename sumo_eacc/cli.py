"""Command line: parse, call one function, print, exit code.

Each subcommand lives in ``sumo_eacc.commands.<name>`` with ``add_arguments(parser)`` and
``main(args) -> int``. Bad input (``InputError``, unreadable files) becomes one line on stderr
and exit code 2; never a traceback.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .errors import InputError

COMMANDS = {
    "engine": "the scaled bus engine: fits per gear, BSFC map",
    "fuel": "fuel of a speed trace (CSV) through the bus model",
    "run": "co-simulate a scenario in SUMO with a controller",
    "compare": "run several controllers on one scenario and tabulate",
    "paper": "reproduce the paper's tables and figures in SUMO",
    "bench": "closed-loop solver benchmark (N = 8, 15, 25)",
    "sweep": "scenario study over a grid of runs, resumable",
    "report": "aggregate a sweep folder into Markdown and plots",
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sumo-eacc", description=__doc__.splitlines()[0])
    from . import __version__

    parser.add_argument("--version", action="version", version=f"sumo-eacc {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, help_text in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        module = importlib.import_module(f".commands.{name}", __package__)
        module.add_arguments(p)
        p.set_defaults(_module=module)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args._module.main(args) or 0)
    except InputError as exc:
        print(f"sumo-eacc {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:  # unreadable/unwritable paths (a file where a folder must be, disk full, ...)
        where = f": {exc.filename}" if exc.filename else ""
        print(f"sumo-eacc {args.command}: error: {' '.join(str(exc.strerror or exc).split())}{where}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"sumo-eacc {args.command}: interrupted; complete results only were kept", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
