"""sumo-eacc: a city bus driven by an eco-driving MPC (HMPC-EACC) in SUMO, with fuel, safety and
comparison studies.

Each subcommand lives in ``sumo_eacc.commands.<name>`` with ``add_arguments(parser)`` and
``main(args) -> int``. Bad input (``InputError``, unreadable files, a bad option) becomes one line
on stderr and exit code 2; never a traceback. Every command takes ``-v/--verbose`` and
``--quiet`` (``sumo_eacc.console``); ``run`` passes everything after ``--`` to SUMO.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .errors import InputError

DESCRIPTION = ("Co-simulate a city bus driven by an eco-driving MPC (HMPC-EACC, pulse-and-glide, "
               "traffic-light information) in SUMO; compare it with a baseline MPC and SUMO's own drivers.")
EPILOG = ("Quick start: sumo-eacc run paper_corridor --until 300 --plot; "
          "sumo-eacc COMMAND --help for the options of a command.")

COMMANDS = {
    "run": "co-simulate a scenario in SUMO with one controller (trace.parquet, summary.json)",
    "plot": "figures of a run or compare folder: speed, space-time, engine, forces, fuel, gap",
    "compare": "run several controllers on one scenario and tabulate fuel, time, safety",
    "paper": "reproduce the paper's tables and figures in SUMO",
    "sweep": "scenario study over a grid of runs, resumable",
    "report": "aggregate a sweep folder into Markdown and plots",
    "bench": "closed-loop solver benchmark (N = 8, 15, 25)",
    "engine": "the scaled bus engine: fits per gear, BSFC map",
    "fuel": "fuel of a speed trace (CSV) through the bus model",
}

#: commands that pass what follows ``--`` on to SUMO
SUMO_PASSTHROUGH = ("run",)


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (``sumo-eacc run: error: ...``) and exit code 2."""

    def error(self, message):  # noqa: D401 - argparse API
        if "--sumo-args: expected one argument" in message:   # argparse takes "--opt" for an option
            message += ": write --sumo-args=--OPTION, or put SUMO's options after --"
        print(f"{self.prog}: error: {message} (see {self.prog} --help)", file=sys.stderr)
        raise SystemExit(2)


def versions_text() -> str:
    """The ``--version`` text: package, SUMO, CVXPY, the solvers, Python (no heavy imports)."""
    import platform
    from importlib import metadata

    from . import __version__

    def v(dist):
        try:
            return metadata.version(dist)
        except metadata.PackageNotFoundError:
            return None

    lines = [f"sumo-eacc {__version__}"]
    sumo = v("eclipse-sumo")
    lines.append(f"SUMO {sumo or 'not installed'}" + (f" (libsumo {v('libsumo')})" if v("libsumo") else ""))
    lines.append(f"CVXPY {v('cvxpy') or v('cvxpy-base') or 'not installed'}")
    solvers = [("DAQP", "daqp", "exact MIQP branch & bound DAQP_BNB, the default"), ("SCIP", "pyscipopt", ""),
               ("CLARABEL", "clarabel", ""), ("OSQP", "osqp", ""), ("HiGHS", "highspy", ""),
               ("Gurobi", "gurobipy", ""), ("ECOS", "ecos", ""), ("SCS", "scs", "")]
    found = []
    for name, dist, what in solvers:
        ver = v(dist)
        if ver:
            found.append(f"{name} {ver}" + (f" ({what})" if what else "") if dist != "pyscipopt"
                         else f"SCIP (PySCIPOpt {ver})")
    lines.append("solvers: " + (", ".join(found) if found else "none"))
    lines.append(f"Python {platform.python_version()}")
    return "\n".join(lines)


class _VersionAction(argparse.Action):
    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        print(versions_text())
        parser.exit()


def _add_common(p: argparse.ArgumentParser, name: str) -> None:
    """``-v/--verbose`` and ``--quiet`` on every command (unless the command defines them)."""
    have = p._option_string_actions
    if "-v" not in have and "--verbose" not in have:
        p.add_argument("-v", "--verbose", action="count", default=0,
                       help="more detail on stderr: notes, SUMO's warnings (run), -vv debug logging")
    if "--quiet" not in have:
        p.add_argument("--quiet", action="store_true",
                       help="only warnings and errors on stderr (no progress, no notes)")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="sumo-eacc", description=DESCRIPTION, epilog=EPILOG)
    parser.add_argument("--version", action=_VersionAction,
                        help="print the versions of sumo-eacc, SUMO, CVXPY and the solvers, and exit")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)
    for name, help_text in COMMANDS.items():
        module = importlib.import_module(f".commands.{name}", __package__)
        p = sub.add_parser(name, help=help_text, description=getattr(module, "DESCRIPTION", help_text))
        module.add_arguments(p)
        _add_common(p, name)
        p.set_defaults(_module=module)
    return parser


def _split_passthrough(argv: list[str]) -> tuple[list[str], list[str] | None]:
    if "--" not in argv:
        return argv, None
    i = argv.index("--")
    return argv[:i], argv[i + 1:]


def _option_of_path(parser, args, filename) -> str | None:
    """The option (``--out DIR``) or argument whose path is ``filename``, holds it or lies under it,
    to name it in the error of an unreadable or unwritable path; None when no option gave that path."""
    from pathlib import Path

    if not filename:
        return None
    target = Path(str(filename)).absolute()
    sub = parser._subparsers._group_actions[0].choices.get(args.command) if parser._subparsers else None
    for action in (sub._actions if sub is not None else []):
        value = getattr(args, action.dest, None)
        if not isinstance(value, str) or not value or action.dest == "command":
            continue
        p = Path(value).absolute()
        if p == target or p in target.parents or target in p.parents:   # a file in it, or a folder on its way
            name = action.option_strings[-1] if action.option_strings else action.metavar or action.dest.upper()
            return f"{name} {value}"
    return None


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    argv, trailing = _split_passthrough(argv)
    parser = build_parser()
    args = parser.parse_args(argv)
    from . import console

    console.configure(quiet=getattr(args, "quiet", False), verbose=getattr(args, "verbose", 0))
    if trailing is not None:
        if args.command not in SUMO_PASSTHROUGH:
            print(f"sumo-eacc {args.command}: error: options after -- go to SUMO, which only "
                  f"{', '.join(SUMO_PASSTHROUGH)} starts directly", file=sys.stderr)
            return 2
    args.sumo_trailing = trailing or []
    try:
        return int(args._module.main(args) or 0)
    except InputError as exc:
        print(f"sumo-eacc {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `sumo-eacc ... | head`: the reader left; nothing to report
        return 0
    except OSError as exc:  # unreadable/unwritable paths (a file where a folder must be, disk full, ...)
        option = _option_of_path(parser, args, exc.filename)
        where = f": {exc.filename}" if exc.filename and not (option and option.endswith(f" {exc.filename}")) else ""
        print(f"sumo-eacc {args.command}: error: {option + ': ' if option else ''}"
              f"{' '.join(str(exc.strerror or exc).split())}{where}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"sumo-eacc {args.command}: interrupted; complete results only were kept", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
