"""The SUMO command line of a co-simulation: what sumo-eacc sets, what the user may change.

``build(...) -> SumoCommand`` is the one place the options handed to SUMO are assembled, in this
order of precedence (later wins): sumo-eacc's settings < a peer's settings (e.g. the GLOSA
device) < the user's own options (``run --sumo-args "..."`` or everything after ``--``) — except
the options in ``FIXED``, which the co-simulation depends on and which are refused with the
reason when a user names them. ``describe()`` is the line ``run`` prints at start.

Set by sumo-eacc (``SETTINGS``; the user's explicit choice wins):

=============================  ======  ==================================================
option                         value   why
=============================  ======  ==================================================
collision.action               warn    collisions are detected and counted; nobody vanishes
collision.mingap-factor        0       a collision is a physical overlap, not minGap
collision.check-junctions      true    collisions inside junctions count too
no-warnings                    true    SUMO's warnings hidden (shown with ``-v`` or --gui)
no-step-log, duration-log...   true    no SUMO progress output between our lines
=============================  ======  ==================================================

Fixed (``FIXED``, refused from the user with the reason): ``step-length`` 0.2 s,
``seed`` (sumo-eacc's ``--seed``), ``begin`` / ``end`` (``--begin`` / ``--until``), the
configuration and net files (the scenario), and options that make SUMO exit or do something
else than simulate (``--help``, ``--save-configuration``, ...). ``collision.action none`` is
refused (collisions would go unseen) and so is ``device.glosa.use-queue`` (SUMO 1.28 segfaults
with it on the shipped corridor).

SUMO's own outputs (``--sumo-output fcd,emission,tripinfo``): written for **all vehicles** into
the run folder as ``fcd.parquet``, ``emission.parquet``, ``tripinfo.parquet`` (SUMO >= 1.24
picks the format from the extension: ``parquet``, ``csv`` or ``xml``); SUMO writes them to
``.partial-<name>`` files that are renamed into place only when the run completes. Tripinfo
includes the vehicles still driving at the end (``tripinfo-output.write-unfinished``).

Network totals (``build(network=True)``; ``sumo-eacc run --network on``, the default of every
command): SUMO writes tripinfo of all vehicles (unfinished included) and every vehicle carries the
emissions device (``--device.emissions.probability 1``, set by sumo-eacc, the user's value wins);
``cosim.network`` turns the file into ``summary["network"]``. Without ``--sumo-output tripinfo``
the file is a hidden one in the run folder, removed once read; with it, the kept
``tripinfo.<format>`` is read. A user's own ``--tripinfo-output`` in ``--sumo-args`` wins: then the
run has no network totals (a note says so).

Option names and types are read from SUMO itself (``sumo --save-template``), so an unknown or
misspelt option is a one-line input error before SUMO starts.
"""

from __future__ import annotations

import shlex
import shutil
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from ..errors import InputError

STEP_LENGTH_S = 0.2

#: option -> (value, why); sumo-eacc's settings a user may override
SETTINGS: dict[str, tuple[str, str]] = {
    "collision.action": ("warn", "collisions are detected and counted, the vehicles keep driving"),
    "collision.mingap-factor": ("0", "a collision is a physical overlap, not a minGap violation"),
    "collision.check-junctions": ("true", "collisions inside junctions count too"),
    "no-step-log": ("true", "no SUMO step log between sumo-eacc's progress lines"),
    "duration-log.disable": ("true", "no SUMO duration log"),
    "no-warnings": ("true", "SUMO's warnings are hidden (shown with -v or --gui)"),
}

#: option -> why it is refused when the user names it
FIXED: dict[str, str] = {
    "step-length": "the MPC, the safety supervisor and the fuel accounting are built for 0.2 s steps",
    "seed": "use sumo-eacc's --seed S (recorded in summary.json)",
    "begin": "use sumo-eacc's --begin S",
    "end": "use sumo-eacc's --until S",
    "configuration-file": "the scenario names the configuration",
    "net-file": "the scenario's configuration names the network",
    "remote-port": "sumo-eacc connects to SUMO itself",
    "num-clients": "sumo-eacc connects to SUMO itself",
    "help": "SUMO would only print its help; see sumo --help",
    "version": "SUMO would only print its version; see sumo-eacc --version",
    "save-configuration": "SUMO would write the configuration and exit without simulating",
    "save-template": "SUMO would write a template and exit without simulating",
    "save-schema": "SUMO would write a schema and exit without simulating",
    "device.glosa.use-queue": "SUMO 1.28 crashes (segmentation fault) with it on the shipped corridor",
}

#: --sumo-output kind -> SUMO option
OUTPUT_OPTIONS = {"fcd": "fcd-output", "emission": "emission-output", "tripinfo": "tripinfo-output"}
OUTPUT_FORMATS = ("parquet", "csv", "xml")
#: the hidden tripinfo file of the network totals in a run folder (read, then removed)
NETWORK_FILE = ".network-tripinfo.parquet"
_BOOL_VALUES = {"true", "false", "on", "off", "yes", "no", "1", "0", "x", "-"}


@lru_cache(maxsize=1)
def sumo_options() -> dict[str, tuple[str, str]]:
    """Every option SUMO knows: name or synonym -> (canonical name, type), from
    ``sumo --save-template`` (cached per process)."""
    from .driver import _sumo_binary

    try:
        p = subprocess.run([_sumo_binary(False), "--save-template", "/dev/stdout"], capture_output=True,
                           text=True, timeout=60)
        root = ET.fromstring(p.stdout)
    except (OSError, subprocess.SubprocessError, ET.ParseError) as exc:  # pragma: no cover - broken install
        raise InputError(f"cannot ask SUMO for its options: {exc}") from None
    out: dict[str, tuple[str, str]] = {}
    for section in root:
        for opt in section:
            typ = opt.get("type", "STR")
            out[opt.tag] = (opt.tag, typ)
            for syn in (opt.get("synonymes") or "").split():
                out.setdefault(syn, (opt.tag, typ))
    return out


@dataclass(frozen=True)
class UserOption:
    name: str                 # canonical SUMO name, no dashes
    value: str | None         # None: a flag given without a value (BOOL: true)
    tokens: tuple[str, ...]   # as the user wrote it


def parse_user_args(tokens) -> list[UserOption]:
    """The user's SUMO options (``--name value``, ``--name=value``, ``-x value``, BOOL flags with
    or without a value); InputError on anything SUMO would not accept as an option."""
    tokens = list(tokens)
    if not tokens:
        return []
    known = sumo_options()
    out: list[UserOption] = []
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if not tok.startswith("-") or tok in ("-", "--"):
            raise InputError(f"SUMO option expected, got {tok!r} (write --sumo-args \"--name value ...\")")
        raw = tok.lstrip("-")
        value = None
        if "=" in raw:
            raw, value = raw.split("=", 1)
        if raw not in known:
            raise InputError(f"SUMO has no option {tok.split('=')[0]!r} (see sumo --help)")
        name, typ = known[raw]
        used = [tok]
        if value is None:
            nxt = tokens[i + 1] if i + 1 < len(tokens) else None
            if typ == "BOOL":
                if nxt is not None and nxt.lower() in _BOOL_VALUES:
                    value = nxt
                    used.append(nxt)
            elif nxt is None or (nxt.startswith("--") and nxt.lstrip("-").split("=")[0] in known):
                raise InputError(f"SUMO option {tok} needs a value")
            else:
                value = nxt
                used.append(nxt)
        out.append(UserOption(name, value, tuple(used)))
        i += len(used)
    return out


def split_sumo_args(text: str | None, trailing=()) -> list[str]:
    """``--sumo-args "..."`` (shell-quoted) plus everything after ``--``."""
    try:
        toks = shlex.split(text) if text else []
    except ValueError as exc:
        raise InputError(f"--sumo-args: {exc}") from None
    return toks + list(trailing or ())


def check_user_args(tokens) -> list[UserOption]:
    """Parse and apply the refusals (see module doc); returns the options."""
    opts = parse_user_args(tokens)
    for o in opts:
        if o.name in FIXED:
            raise InputError(f"SUMO option --{o.name} cannot be changed: {FIXED[o.name]}")
        if o.name == "collision.action" and (o.value or "").strip() == "none":
            raise InputError("--collision.action none is refused: collisions would go unseen and uncounted "
                             "(warn, teleport or remove are fine)")
        kind = next((k for k, v in OUTPUT_OPTIONS.items() if v == o.name), None)
        if kind is not None and o.value is None:
            raise InputError(f"SUMO option --{o.name} needs a file name")
    names = [o.name for o in opts]
    dup = next((n for n in names if names.count(n) > 1), None)
    if dup:
        raise InputError(f"SUMO option --{dup} given twice")
    return opts


def parse_outputs(text: str | None) -> tuple[str, ...]:
    """``--sumo-output fcd,emission,tripinfo`` (or ``all``) -> kinds."""
    if not text:
        return ()
    items = [x.strip().lower() for x in str(text).split(",") if x.strip()]
    if items == ["all"]:
        return tuple(OUTPUT_OPTIONS)
    for x in items:
        if x not in OUTPUT_OPTIONS:
            raise InputError(f"--sumo-output: unknown output {x!r}; choose from {', '.join(OUTPUT_OPTIONS)} or all")
    return tuple(dict.fromkeys(items))


@dataclass
class SumoCommand:
    argv: list[str]                                     # without the binary
    settings: dict[str, tuple[str, str]]                # option -> (value, who: sumo-eacc|peer|user)
    notes: list[str] = field(default_factory=list)
    outputs: dict[str, tuple[Path, Path]] = field(default_factory=dict)   # kind -> (partial, final)
    tmp_dir: Path | None = None
    #: the tripinfo file the network totals are read from after the run: a kept output's final
    #: path, or a hidden file (``network_hidden``) removed once read; None: no network totals
    network_file: Path | None = None
    network_hidden: bool = False

    def cleanup(self) -> None:
        """Remove the temporary files SUMO has read at start (peer vTypes)."""
        if self.tmp_dir is not None:
            shutil.rmtree(self.tmp_dir, ignore_errors=True)
            self.tmp_dir = None

    def finish_outputs(self) -> dict[str, Path]:
        """Move SUMO's completed outputs into place (after SUMO closed them)."""
        done = {}
        for kind, (partial, final) in self.outputs.items():
            if partial.exists():
                partial.replace(final)
                done[final.name] = final
        return done

    def discard_outputs(self) -> None:
        for partial, _ in self.outputs.values():
            if partial.exists():
                partial.unlink()
        self.discard_network_file()

    def discard_network_file(self) -> None:
        """Remove the hidden tripinfo file of the network totals (read, or of a failed run)."""
        if self.network_hidden and self.network_file is not None and self.network_file.exists():
            self.network_file.unlink()


def build(scenario, *, until_s: float, seed: int, begin_s: float | None = None, dt: float = STEP_LENGTH_S,
          gui: bool = False, user_args=(), peer=None, bus_ids=(), outputs=(), output_format: str = "parquet",
          out_dir: Path | None = None, show_warnings: bool = False, network: bool = False) -> SumoCommand:
    """The SUMO options of one run (see module doc); ``network``: what the network totals need
    (tripinfo of all vehicles, the emissions device on every vehicle; needs ``out_dir``)."""
    user = check_user_args(user_args)
    user_names = {o.name for o in user}
    settings: dict[str, tuple[str, str]] = {}
    notes: list[str] = []
    argv = ["-c", str(scenario.sumocfg), "--step-length", f"{dt:g}", "--seed", str(int(seed))]
    settings["step-length"] = (f"{dt:g}", "sumo-eacc")
    settings["seed"] = (str(int(seed)), "sumo-eacc")
    if begin_s is not None:
        argv += ["--begin", f"{begin_s:g}"]
        settings["begin"] = (f"{begin_s:g}", "sumo-eacc")
    end = until_s + 10 * dt
    argv += ["--end", f"{end:g}"]
    settings["end"] = (f"{end:g}", "sumo-eacc")
    for name, (value, _) in SETTINGS.items():
        if name == "no-warnings" and (gui or show_warnings):
            continue
        if name not in user_names:
            argv += [f"--{name}", value]
            settings[name] = (value, "sumo-eacc")
    # the peer's options (e.g. the GLOSA device): the user's own choice wins
    peer_opts: list[list[str]] = []
    merged: set[str] = set()   # lists of vehicle ids: the peer's and the user's together
    if peer is not None and hasattr(peer, "sumo_args"):
        toks = list(peer.sumo_args(list(bus_ids)))
        i = 0
        while i < len(toks):
            name = toks[i].lstrip("-")
            has_val = i + 1 < len(toks) and not toks[i + 1].startswith("--")
            pair = toks[i:i + 2] if has_val else toks[i:i + 1]
            i += len(pair)
            mine = next((o for o in user if o.name == name), None)
            if mine is not None:
                if name != "device.glosa.explicit" or not mine.value or len(pair) < 2:
                    continue   # the user's own choice wins
                pair = [pair[0], ",".join(dict.fromkeys(pair[1].split(",") + mine.value.split(",")))]
                merged.add(name)
            peer_opts.append(pair)
            settings[name] = (pair[1] if len(pair) > 1 else "true", "peer")
    for pair in peer_opts:
        argv += pair
    # additional files a peer needs (a vType with another car-following model) are appended to
    # the configuration's (or the user's) --additional-files: SUMO's command line replaces a list
    tmp_dir = None
    extra_xml = peer.sumo_additional(scenario) if peer is not None and hasattr(peer, "sumo_additional") else None
    user_add = next((o for o in user if o.name == "additional-files"), None)
    if extra_xml:
        tmp_dir = Path(tempfile.mkdtemp(prefix="sumo-eacc-"))
        f = tmp_dir / "peer_vtypes.add.xml"
        f.write_text(extra_xml)
        base = [x for x in (user_add.value or "").split(",") if x] if user_add else \
            [str(a) for a in scenario.additional_files]
        argv += ["--additional-files", ",".join(base + [str(f)])]
        settings["additional-files"] = (",".join(base + ["<peer vTypes>"]), "peer")
    for o in user:
        if (o is user_add and extra_xml) or o.name in merged:
            continue
        argv += [f"--{o.name}"] + ([o.value] if o.value is not None else [])
        settings[o.name] = (o.value if o.value is not None else "true", "user")
        if o.name in ("additional-files", "route-files"):
            notes.append(f"--{o.name} from --sumo-args replaces the configuration's list (SUMO's rule): "
                         "name every file you need")
    # SUMO's native outputs of all vehicles
    outs: dict[str, tuple[Path, Path]] = {}
    if outputs:
        if out_dir is None:
            raise InputError("--sumo-output needs an output folder (--out)")
        if output_format not in OUTPUT_FORMATS:
            raise InputError(f"--sumo-output-format: choose from {', '.join(OUTPUT_FORMATS)}, got {output_format!r}")
        out_dir = Path(out_dir)
        for kind in outputs:
            opt = OUTPUT_OPTIONS[kind]
            if opt in user_names:
                raise InputError(f"--sumo-output {kind} and --{opt} in --sumo-args: give one of them")
            final = out_dir / f"{kind}.{output_format}"
            partial = out_dir / f".partial-{kind}.{output_format}"
            outs[kind] = (partial, final)
            argv += [f"--{opt}", str(partial)]
            settings[opt] = (final.name, "sumo-eacc")
            if kind == "tripinfo" and "tripinfo-output.write-unfinished" not in user_names:
                argv += ["--tripinfo-output.write-unfinished", "true"]
    cmd = SumoCommand(argv=argv, settings=settings, notes=notes, outputs=outs, tmp_dir=tmp_dir)
    if network:
        _network_options(cmd, user_names, out_dir)
    return cmd


def _network_options(cmd: SumoCommand, user_names: set[str], out_dir: Path | None) -> None:
    """The options of the network totals (module doc): tripinfo of all vehicles, the emissions
    device on every vehicle."""
    from .network import NETWORK_SETTINGS

    for name, (value, _) in NETWORK_SETTINGS.items():
        if name not in user_names:
            cmd.argv += [f"--{name}", value]
            cmd.settings[name] = (value, "sumo-eacc")
    if "tripinfo" in cmd.outputs:
        cmd.network_file = cmd.outputs["tripinfo"][1]
    elif "tripinfo-output" in user_names:
        cmd.notes.append("--tripinfo-output in --sumo-args: your tripinfo file wins, so this run has no network "
                         "totals (use --sumo-output tripinfo for both)")
    elif out_dir is not None:
        cmd.network_file = Path(out_dir) / NETWORK_FILE
        cmd.network_hidden = True
        cmd.argv += ["--tripinfo-output", str(cmd.network_file), "--tripinfo-output.write-unfinished", "true"]
        cmd.settings["tripinfo-output"] = ("(for the network totals; not kept)", "sumo-eacc")


def drop_network_file(out_dir: Path | None) -> None:
    """Remove the hidden tripinfo of the network totals a run that failed or was interrupted
    left in its folder (SUMO writes it while it runs; it is never a result)."""
    if out_dir is not None and (Path(out_dir) / NETWORK_FILE).is_file():
        (Path(out_dir) / NETWORK_FILE).unlink()


def prepare_outputs(cmd: SumoCommand) -> None:
    """Create the run folder for SUMO's outputs and drop partial files of an interrupted run."""
    for partial, _ in cmd.outputs.values():
        partial.parent.mkdir(parents=True, exist_ok=True)
        if partial.exists():
            partial.unlink()
    if cmd.network_hidden and cmd.network_file is not None:
        cmd.network_file.parent.mkdir(parents=True, exist_ok=True)
        cmd.discard_network_file()


_LABELS = {"step-length": "step length {} s (fixed)", "seed": "seed {} (--seed)", "begin": "begin {} s (--begin)",
           "end": "end {} s (--until + 2 s)", "collision.action": "collision action {}",
           "collision.mingap-factor": "collision min-gap factor {}",
           "collision.check-junctions": "collisions checked in junctions",
           "no-warnings": "SUMO warnings hidden (-v shows them)"}


def describe(cmd: SumoCommand) -> str:
    """One line: the settings sumo-eacc chose, and what the user and the peer changed."""
    ours, peer, user, outs = [], [], [], []
    for name, (value, who) in cmd.settings.items():
        if who == "sumo-eacc" and name in _LABELS:
            ours.append(_LABELS[name].format(value))
        elif who == "sumo-eacc" and name in OUTPUT_OPTIONS.values():
            if not value.startswith("("):   # the network totals' hidden tripinfo is not an output
                outs.append(value)
        elif who == "sumo-eacc" and name == "device.emissions.probability":
            ours.append("network totals from tripinfo with the emissions device on every vehicle")
        elif who == "peer":
            peer.append(f"--{name} {value}")
        elif who == "user":
            user.append(f"--{name} {value}")
    line = "SUMO settings by sumo-eacc: " + ", ".join(ours)
    if "no-warnings" not in cmd.settings:
        line += ", SUMO warnings shown"
    if peer:
        line += "; by the peer: " + " ".join(peer)
    if user:
        line += "; yours (they win): " + " ".join(user)
    if outs:
        line += "; SUMO outputs: " + ", ".join(outs)
    return line + " (change with --sumo-args)"


def check_display() -> None:
    """``--gui`` needs a display (X11 or Wayland on Linux) and the sumo-gui binary: a one-line
    input error now instead of TraCI retrying to connect to a GUI that never started."""
    import os
    import sys

    from .driver import _sumo_binary

    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise InputError("--gui needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set "
                         "(run without --gui, or under xvfb-run)")
    gui = Path(_sumo_binary(True))
    if not gui.exists() and shutil.which("sumo-gui") is None:
        raise InputError(f"--gui: sumo-gui not found ({gui})")
