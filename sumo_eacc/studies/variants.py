"""SUMO input variants: a run parameter that SUMO's own files define, realized by writing a
variant of the scenario (``build_variant``), used by the runner for sweep runs.

=================  ================================================================================
parameter          how
=================  ================================================================================
``dwell_s``        every ``<stop>`` of a bus (on the vehicle, trip, flow or its ``<route>``) gets
                   ``duration`` = dwell_s (``until`` dropped); the MPC plans with the same dwell
``offset_shift_s`` an additional file re-loads every traffic light's active program (the last
                   ``tlLogic`` of its id in the net and the additional files, SUMO's load order)
                   as program ``sweep_shift`` with ``offset`` + shift (mod cycle)
``demand_scale``   SUMO's ``--scale``, with the buses and the lead exempted through their vType
                   ``scale`` (a vType shared with scaled traffic is copied for them)
=================  ================================================================================

The variant's files go into one folder: a configuration that points at the original files,
plus modified copies of only the files that change. Files are read as the scenario reader
reads them (``sumo_eacc.sumo_inputs``): gzip recognized by content, ``<include href>`` inlined
into a modified copy (so it does not depend on where it is written), SUMO's option synonyms in
the configuration; which vehicles are buses is the scenario reader's decision
(``Scenario.vehicles``: vType, vTypeDistribution, default types).
"""

from __future__ import annotations

import copy
import dataclasses
import xml.etree.ElementTree as ET
from pathlib import Path

from ..errors import InputError
from ..provenance import atomic_write
from ..sumo_inputs import CFG_OPTIONS, VEHICLE_TAGS, include_path, open_xml, parse_xml

VARIANT_KEYS = ("dwell_s", "offset_shift_s", "demand_scale")
_FILE_OPTIONS = ("net-file", "route-files", "additional-files")


def _fmt_num(x: float) -> str:
    return f"{x:.10g}"


def _inline_includes(root: ET.Element, path: Path, chain: tuple = ()) -> ET.Element:
    """``root`` with every ``<include href>`` replaced by the included file's children (the
    included root is transparent, as SUMO reads it), recursively."""
    for parent in list(root.iter()):
        for i, el in reversed(list(enumerate(list(parent)))):
            inc = include_path(el, path)
            if inc is None:
                continue
            if inc in chain or inc == path:
                raise InputError(f"{path}: <include> loop through {inc.name}")
            sub = _inline_includes(parse_xml(inc, "included file"), inc, chain + (path,))
            parent.remove(el)
            for j, child in enumerate(list(sub)):
                parent.insert(i + j, child)
    return root


def _parse(path: Path, what: str) -> ET.ElementTree:
    return ET.ElementTree(_inline_includes(parse_xml(path, what), path))


def _write_xml(tree: ET.ElementTree, path: Path) -> None:
    ET.indent(tree)
    atomic_write(path, lambda tmp: tree.write(tmp, encoding="UTF-8", xml_declaration=True))


def _vehicle_elements(root: ET.Element):
    """Vehicles, trips and flows SUMO inserts: children of the file's root."""
    return [el for el in root if el.tag in VEHICLE_TAGS]


def _is_bus(scenario, veh: ET.Element) -> bool:
    d = (scenario.vehicles or {}).get(veh.get("id", ""))
    return d is not None and d.get("vclass") == "bus"


def _set_dwell(scenario, trees: dict, dwell: float, changed: set) -> str:
    routes = {el.get("id"): (p, el) for p, t in trees.items() for el in t.getroot().iter("route") if el.get("id")}
    n = 0
    for p, t in trees.items():
        for veh in _vehicle_elements(t.getroot()):
            if not _is_bus(scenario, veh):
                continue
            stops = list(veh.iter("stop"))
            rp = routes.get(veh.get("route", ""))
            if rp is not None:
                stops += list(rp[1].iter("stop"))
                changed.add(rp[0])
            for s in stops:
                s.set("duration", _fmt_num(dwell))
                s.attrib.pop("until", None)
                n += 1
            if stops:
                changed.add(p)
    if n == 0:
        raise InputError(f"dwell_s: scenario {scenario.name} has no bus <stop> to change")
    return f"dwell_s: {n} bus stops set to {dwell:g} s"


def _exempt_from_scale(scenario, trees: dict, scale: float, changed: set) -> str:
    vtypes: dict[str, tuple[Path, ET.Element, ET.Element]] = {}   # id -> (file, parent, element)
    for p, t in trees.items():
        for parent in t.getroot().iter():
            for el in list(parent):
                if el.tag == "vType" and el.get("id"):
                    vtypes[el.get("id")] = (p, parent, el)
    vehicles = [(p, v) for p, t in trees.items() for v in _vehicle_elements(t.getroot())]
    exempt = [(p, v) for p, v in vehicles if _is_bus(scenario, v) or v.get("id") == scenario.lead_id]
    exempt_ids = {id(v) for _, v in exempt}
    used_by_others = {v.get("type", "DEFAULT_VEHTYPE") for _, v in vehicles if id(v) not in exempt_ids}
    done: dict[str, str] = {}
    for p, veh in exempt:
        t = veh.get("type", "DEFAULT_VEHTYPE")
        if t not in done:
            if t not in vtypes:
                raise InputError(f"demand_scale: vehicle {veh.get('id')} uses the type {t} without a <vType> "
                                 "in the route/additional files; give it one so it can be exempted from scaling")
            fp, parent, el = vtypes[t]
            target = el
            if t in used_by_others:   # shared with scaled traffic: give the exempt ones a copy
                target = copy.deepcopy(el)
                target.set("id", f"{t}__unscaled")
                parent.insert(list(parent).index(el) + 1, target)
            old = float(target.get("scale", "1"))
            # x(1 + 1e-9): SUMO's quota floors scale·count; never lose a bus to rounding
            target.set("scale", _fmt_num(old / scale * (1 + 1e-9)))
            done[t] = target.get("id")
            changed.add(fp)
        if done[t] != t:
            veh.set("type", done[t])
            changed.add(p)
    return f"demand_scale: SUMO --scale {scale:g}; exempt: {', '.join(sorted(v.get('id') for _, v in exempt))}"


def _shifted_programs(scenario, shift: float, path: Path) -> str:
    """The additional file re-loading every light's active program with its offset shifted."""
    active: dict[str, ET.Element] = {}   # tls id -> its last tlLogic in SUMO's load order
    for f in (scenario.net_file, *scenario.additional_files):
        with open_xml(f) as fh:
            for _, el in ET.iterparse(fh, events=("end",)):
                if el.tag == "tlLogic" and el.get("id"):
                    active[el.get("id")] = copy.deepcopy(el)
    if not active:
        raise InputError(f"offset_shift_s: the network of {scenario.name} has no traffic lights")
    add = ET.Element("additional")
    for el in active.values():
        cycle = sum(float(ph.get("duration", "0")) for ph in el.iter("phase"))
        tl = ET.SubElement(add, "tlLogic", dict(el.attrib))
        tl.set("programID", "sweep_shift")
        off = float(el.get("offset", "0")) + shift
        tl.set("offset", _fmt_num(off % cycle if cycle > 0 else off))
        for child in el:
            tl.append(copy.deepcopy(child))
    _write_xml(ET.ElementTree(add), path)
    return f"offset_shift_s: {len(active)} traffic-light programs re-loaded with offset + {shift:g} s (mod cycle)"


def _variant_sumocfg(scenario, route_files, add_files, scale, path: Path) -> None:
    """The scenario's configuration with its file options pointing at the original or modified
    files (SUMO's synonyms replaced by the option names) and, with ``scale``, ``<scale>``."""
    cfg_root = parse_xml(scenario.sumocfg, "sumocfg")
    base = scenario.sumocfg.parent
    file_opts = {"net-file": [scenario.net_file], "route-files": route_files, "additional-files": add_files}
    for parent in list(cfg_root.iter()):
        for el in list(parent):
            name = CFG_OPTIONS.get(el.tag)
            value = el.get("value", el.get("v"))
            if name in _FILE_OPTIONS or (el.tag == "scale" and scale is not None):
                parent.remove(el)     # written anew below
            elif value and el.tag.endswith(("-file", "-files")):
                paths = [Path(x.strip()) for x in value.split(",") if x.strip()]
                el.attrib.pop("v", None)
                el.set("value", ",".join(str(q if q.is_absolute() else (base / q).resolve()) for q in paths))
    inp = cfg_root.find("input")
    if inp is None:
        inp = ET.SubElement(cfg_root, "input")
    for tag, paths in file_opts.items():
        if paths:
            ET.SubElement(inp, tag, value=",".join(str(Path(x).resolve()) for x in paths))
    if scale is not None:
        proc = cfg_root.find("processing")
        if proc is None:
            proc = ET.SubElement(cfg_root, "processing")
        ET.SubElement(proc, "scale", value=_fmt_num(scale))
    _write_xml(ET.ElementTree(cfg_root), path)


def build_variant(scenario, cfg: dict, folder: Path):
    """``(scenario, notes)``: a Scenario whose SUMO files realize ``cfg``'s dwell_s /
    offset_shift_s / demand_scale (module doc), written into ``folder``; the scenario itself
    and no notes when none is set."""
    dwell, shift, scale = (cfg.get(k) for k in VARIANT_KEYS)
    if dwell is None and shift is None and scale is None:
        return scenario, []
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    notes: list[str] = []
    files = list(dict.fromkeys(list(scenario.route_files) + list(scenario.additional_files)))
    trees = {p: _parse(p, "route file") for p in files}
    changed: set[Path] = set()
    if dwell is not None:
        notes.append(_set_dwell(scenario, trees, dwell, changed))
    if scale is not None:
        notes.append(_exempt_from_scale(scenario, trees, scale, changed))
    new_paths: dict[Path, Path] = {}
    for i, p in enumerate(files):
        if p in changed:
            q = folder / f"{i:02d}_{p.name.removesuffix('.gz')}"
            _write_xml(trees[p], q)
            new_paths[p] = q
    route_files = [new_paths.get(p, p) for p in scenario.route_files]
    add_files = [new_paths.get(p, p) for p in scenario.additional_files]
    if shift is not None:
        q = folder / "sweep_offsets.add.xml"
        notes.append(_shifted_programs(scenario, shift, q))
        add_files.append(q)
    cfg_path = folder / scenario.sumocfg.name.removesuffix(".gz")
    _variant_sumocfg(scenario, route_files, add_files, scale, cfg_path)
    overrides = dict(scenario.controller_overrides)
    if dwell is not None:
        overrides["dwell_s"] = float(dwell)
    variant = dataclasses.replace(scenario, sumocfg=cfg_path, route_files=tuple(route_files),
                                  additional_files=tuple(add_files), controller_overrides=overrides,
                                  notes=tuple(scenario.notes) + tuple(notes))
    return variant, notes
