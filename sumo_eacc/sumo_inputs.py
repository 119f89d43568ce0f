"""SUMO's input files, read the way SUMO reads them, before SUMO runs (used by the scenario
loader, the sweep's input variants and the plots).

A configuration with any root element (``<configuration>``, ``<sumoConfiguration>``), SUMO's
option synonyms (``CFG_OPTIONS``), comma-separated file lists relative to the configuration's
folder (``cfg_files``), gzipped files recognized by content (``open_xml``), ``<include
href=...>`` read in place (``walk_xml``), SUMO time values (``sumo_time``), the net checked before
SUMO can crash on it (``check_net``), and the static demand: vehicles/trips/flows of every kind
(number, period, vehsPerHour, probability, end), vTypes and vTypeDistributions
(``static_vehicles``, ``flow_instances``). Every problem is an
:class:`~sumo_eacc.errors.InputError` with one line.
"""

from __future__ import annotations

import gzip
import math
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from pathlib import Path

from .errors import InputError, one_line


#: configuration roots SUMO writes; SUMO itself reads a configuration with any root element
CFG_ROOTS = ("configuration", "sumoConfiguration")
#: the options read from a configuration, under every name SUMO accepts there (its synonyms)
CFG_OPTIONS = {"net-file": "net-file", "n": "net-file", "net": "net-file",
               "route-files": "route-files", "r": "route-files", "routes": "route-files",
               "additional-files": "additional-files", "a": "additional-files", "additional": "additional-files",
               "begin": "begin", "b": "begin", "end": "end", "e": "end"}
#: SUMO's built-in vehicle types (used when the route files do not redefine them)
DEFAULT_VTYPES = {"DEFAULT_VEHTYPE": "passenger", "DEFAULT_PEDTYPE": "pedestrian",
                  "DEFAULT_BIKETYPE": "bicycle", "DEFAULT_TAXITYPE": "taxi", "DEFAULT_RAILTYPE": "rail",
                  "DEFAULT_CONTAINERTYPE": "ignoring"}
VEHICLE_TAGS = ("vehicle", "trip", "flow")
FLOW_KEYS = ("number", "begin", "end", "period", "vehsPerHour", "perHour", "probability")


def open_xml(path: Path):
    """A binary stream of an XML file; gzip is recognized by its content, as SUMO does (a
    gzipped file need not end in ``.gz``)."""
    fh = open(path, "rb")
    if fh.read(2) == b"\x1f\x8b":
        fh.close()
        return gzip.open(path, "rb")
    fh.seek(0)
    return fh


@contextmanager
def reading(path: Path, what: str):
    """Around the reading of ``path`` (a ``what``): an unreadable file, malformed XML or a bad
    gzip stream becomes an InputError with one line."""
    try:
        yield
    except PermissionError:
        raise InputError(f"{path}: cannot read {what} (permission denied)") from None
    except ET.ParseError as exc:
        raise InputError(f"{path}: malformed {what} XML: {one_line(exc)}") from None
    except (OSError, EOFError) as exc:  # a bad gzip stream
        raise InputError(f"{path}: cannot read {what}: {one_line(exc)}") from None


def parse_xml(path: Path, what: str) -> ET.Element:
    """The whole document (small files: configurations)."""
    if not path.is_file():
        raise InputError(f"{what} not found: {path}")
    with reading(path, what), open_xml(path) as fh:
        return ET.parse(fh).getroot()


def include_path(el: ET.Element, path: Path) -> Path | None:
    """The file an ``<include href="FILE"/>`` element of ``path`` names (FILE relative to the
    including file), or None if ``el`` is not one."""
    if el.tag != "include" or not el.get("href"):
        return None
    inc = Path(el.get("href")).expanduser()
    return inc if inc.is_absolute() else (path.parent / inc).resolve()


def walk_xml(path: Path, what: str, outer: tuple = (), chain: tuple = ()):
    """``(ancestors, element)`` at the end of every element of ``path``, streaming (memory stays
    small on big files); ``ancestors`` are the open elements above it, root first.

    SUMO's ``<include href="FILE"/>`` (FILE relative to the including file) is read in place:
    the included file's root is transparent, so its children sit where the include was.
    """
    if not path.is_file():
        raise InputError(f"{what} not found: {path}")
    if path in chain:
        raise InputError(f"{chain[-1]}: <include> loop through {path.name}")
    stack: list[ET.Element] = list(outer)
    top = None                     # this file's root element
    with reading(path, what), open_xml(path) as fh:
        for event, el in ET.iterparse(fh, events=("start", "end")):
            if event == "start":
                if top is None:
                    top = el
                    if outer:      # an included file: its root is transparent
                        continue
                inc = include_path(el, path)
                if inc is not None:
                    if not inc.is_file():
                        raise InputError(f"{path}: included file not found: {inc}")
                    yield from walk_xml(inc, what, tuple(stack), chain + (path,))
                stack.append(el)
                continue
            if el is top and outer:
                continue
            stack.pop()
            yield stack, el
            if len(stack) <= (len(outer) if outer else 1):
                top.clear()        # streaming: a finished child of the root is not kept


def cfg_files(cfg: Path, value: str) -> list[Path]:
    """A file-list option: comma-separated (SUMO 1.28 splits on commas only), relative to the
    configuration's folder."""
    files: list[Path] = []
    for item in value.split(","):
        if item.strip():
            f = Path(item.strip()).expanduser()
            files.append(f if f.is_absolute() else (cfg.parent / f).resolve())
    return files


def sumo_time(text: str | None) -> float | None:
    """A SUMO time value: seconds, or ``[[D:]H:]M:S``; None if it is not one."""
    if text is None:
        return None
    try:
        parts = [float(p) for p in str(text).strip().split(":")]
    except ValueError:
        return None
    if not 1 <= len(parts) <= 4 or not all(math.isfinite(p) for p in parts):
        return None
    seconds = 0.0
    for p, unit in zip(reversed(parts), (1.0, 60.0, 3600.0, 86400.0)):
        seconds += p * unit
    return seconds


def cfg_options(root: ET.Element) -> dict[str, str]:
    """The options of a configuration's root element that ``CFG_OPTIONS`` names, under their
    option names: at any depth (``<input>`` sections or none), ``value=`` or ``v=``, the last
    one given wins."""
    opts: dict[str, str] = {}
    for el in root.iter():
        name = CFG_OPTIONS.get(el.tag)
        value = el.get("value", el.get("v"))
        if el is not root and name and value is not None:
            opts[name] = value
    return opts


def read_sumocfg(cfg: Path) -> tuple[Path, list[Path], list[Path], float | None]:
    """(net, route files, additional files, end) of a SUMO configuration, read the way SUMO reads
    one: any root element (``<configuration>``, ``<sumoConfiguration>``), options at any depth
    (``<input>`` sections or none) as ``value=`` or ``v=``, SUMO's synonyms (``n``, ``net``, ``r``,
    ``a``, ...), comma-separated file lists relative to the configuration's folder, gzipped
    files."""
    root = parse_xml(cfg, "sumocfg")
    opts = cfg_options(root)
    nets = cfg_files(cfg, opts.get("net-file", ""))
    if not nets and root.tag not in CFG_ROOTS:
        raise InputError(f"{cfg}: not a SUMO configuration (root element <{root.tag}>, no net-file)")
    if len(nets) != 1:
        raise InputError(f"{cfg}: needs exactly one net-file, found {len(nets)}")
    routes = cfg_files(cfg, opts.get("route-files", ""))
    adds = cfg_files(cfg, opts.get("additional-files", ""))
    for f, what in [(nets[0], "net-file")] + [(r, "route file") for r in routes] + [(a, "additional file") for a in adds]:
        if not f.is_file():
            raise InputError(f"{cfg}: {what} not found: {f}")
    end = None
    if "end" in opts:
        end = sumo_time(opts["end"])
        if end is None:
            raise InputError(f"{cfg}: <end value=...> is not a number: {opts['end']!r}")
    check_net(nets[0])
    return nets[0], routes, adds, end


def check_net(net: Path) -> None:
    """The net must be well-formed XML with root <net> and at least one lane.

    Checked in full (streaming, also gzipped nets) before SUMO starts: SUMO 1.28 (libsumo and
    the binary alike) segfaults on a well-formed net without edges/lanes, which would kill the
    Python process with no message.
    """
    lanes = 0
    with reading(net, "network"), open_xml(net) as fh:
        root = None
        for event, el in ET.iterparse(fh, events=("start", "end")):
            if root is None:
                root = el
                if el.tag != "net":
                    raise InputError(f"{net}: not a SUMO network (root element <{el.tag}>)")
            elif event == "end":
                lanes += el.tag == "lane"
                if el.tag in ("edge", "junction", "tlLogic", "connection"):
                    root.clear()   # streaming: big OSM nets stay small in memory
    if lanes == 0:
        raise InputError(f"{net}: network has no lanes (empty or not a SUMO network)")


def static_vehicles(files: list[Path]) -> dict:
    """The demand of the route/additional files, as far as it can be known before SUMO runs.

    id -> {"kind" (vehicle|trip|flow), "type", "line", "vclasses" (every vClass the vehicle, or an
    instance of the flow, can have: a vTypeDistribution gives several), "vclass" (the one vClass,
    or ``"bus"`` when a bus is possible among several, else the first), "depart" (s; a flow's
    begin; inf when triggered/unknown) and the flow attributes ``FLOW_KEYS`` as written. Vehicles, trips and flows are those SUMO inserts: children of the
    file's root (or of an included file's root), not e.g. a calibrator's flows.
    """
    vtypes: dict[str, str] = {}
    dists: dict[str, list[str]] = {}
    vehicles: dict[str, dict] = {}
    for f in files:
        for ancestors, el in walk_xml(f, "route file"):
            tag = el.tag
            if tag == "vType":
                vtypes[el.get("id", "")] = el.get("vClass", "passenger")
                if ancestors and ancestors[-1].tag == "vTypeDistribution":
                    dists.setdefault(ancestors[-1].get("id", ""), []).append(el.get("id", ""))
            elif tag == "vTypeDistribution":
                dists.setdefault(el.get("id", ""), []).extend(el.get("vTypes", "").replace(",", " ").split())
            elif tag in VEHICLE_TAGS and len(ancestors) == 1 and el.get("id"):
                a = el.attrib
                depart = sumo_time(a.get("begin", "0") if tag == "flow" else a.get("depart"))
                vehicles[a["id"]] = {
                    "kind": tag, "type": a.get("type", "DEFAULT_VEHTYPE"), "line": a.get("line", ""),
                    "depart": depart if depart is not None else math.inf,
                    **{k: a.get(k) for k in FLOW_KEYS},
                }

    def classes(t: str, seen: frozenset = frozenset()) -> set[str]:
        if t in seen:
            return set()
        if t in dists:
            return set().union(*(classes(m, seen | {t}) for m in dists[t])) if dists[t] else set()
        if t in vtypes:
            return {vtypes[t]}
        return {DEFAULT_VTYPES[t]} if t in DEFAULT_VTYPES else set()

    for d in vehicles.values():
        vc = set().union(*(classes(t.strip()) for t in d["type"].split(",") if t.strip()))
        d["vclasses"] = tuple(sorted(vc))
        d["vclass"] = "bus" if "bus" in vc else (d["vclasses"][0] if vc else "")
    return vehicles


def flow_instances(d: dict, until_s: float, step_s: float) -> int:
    """How many instances (``F.0``, ``F.1``, ...) a flow can insert before ``until_s``: exact for
    ``number`` and a fixed ``period``/``vehsPerHour``, a generous upper bound for random flows
    (``probability``, ``period="exp(rate)"``). Unreadable values count as one instance (SUMO
    itself then says what is wrong)."""
    def num(key):
        try:
            x = float(d.get(key))
        except (TypeError, ValueError):
            return None
        return x if math.isfinite(x) else None

    if num("number") is not None:
        return max(0, int(num("number")))
    begin = sumo_time(d.get("begin")) or 0.0
    end = sumo_time(d.get("end"))
    span = max(0.0, min(until_s, end if end is not None else math.inf) - begin)
    period = str(d.get("period") or "").strip()
    if period.startswith("exp(") and period.endswith(")"):
        try:
            rate = float(period[4:-1])
        except ValueError:
            return 1
        return int(2.0 * rate * span) + 10
    p = num("period")
    for key in ("vehsPerHour", "perHour"):
        if p is None and num(key):
            p = 3600.0 / num(key)
    if p is not None and p > 0:
        return int(span / p) + 2
    if num("probability") is not None:
        return int(span / step_s) + 2
    return 1
