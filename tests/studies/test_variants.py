"""SUMO input variants (``studies.variants``) read the scenario as SUMO reads it: gzip, <include>,
the configuration's option synonyms; a modified copy stands on its own wherever it is written."""

from __future__ import annotations

import gzip
import shutil
import xml.etree.ElementTree as ET

from sumo_eacc.config import NETWORKS_DIR
from sumo_eacc.scenario import load_scenario
from sumo_eacc.studies.variants import build_variant


def _gzipped_included_corridor(tmp_path):
    """paper_corridor with its routes gzipped behind an <include>, loaded through ``r``/``a``/``n``."""
    src = NETWORKS_DIR / "paper_corridor"
    d = tmp_path / "corridor"
    d.mkdir()
    for f in ("paper_corridor.net.xml", "paper_corridor.add.xml"):
        shutil.copy(src / f, d / f)
    (d / "inner").mkdir()
    with gzip.open(d / "inner" / "demand.rou.xml.gz", "wb") as fh:
        fh.write((src / "paper_corridor.rou.xml").read_bytes())
    (d / "routes.xml").write_text('<routes><include href="inner/demand.rou.xml.gz"/></routes>\n')
    (d / "c.sumocfg").write_text('<configuration><input><n v="paper_corridor.net.xml"/><r value="routes.xml"/>'
                                 '<a value="paper_corridor.add.xml"/></input>'
                                 '<time><end value="100"/></time></configuration>\n')
    return d / "c.sumocfg"


def test_variant_of_gzipped_included_routes(tmp_path):
    scenario = load_scenario(_gzipped_included_corridor(tmp_path), bus="bus")
    variant, notes = build_variant(scenario, {"dwell_s": 12.0, "offset_shift_s": 5.0, "demand_scale": 0.5},
                                   tmp_path / "variant")
    assert notes[0] == "dwell_s: 3 bus stops set to 12 s"
    assert notes[1].endswith("exempt: bus") and "3 traffic-light programs" in notes[2]
    (routes,) = variant.route_files
    root = ET.parse(routes).getroot()              # written plain, the include inlined
    assert root.find("include") is None
    bus = next(v for v in root.iter("vehicle") if v.get("id") == "bus")
    assert [s.get("duration") for s in bus.iter("stop")] == ["12", "12", "12"]
    cfg = ET.parse(variant.sumocfg).getroot()
    tags = [el.tag for el in cfg.iter()]
    assert "r" not in tags and "n" not in tags and "a" not in tags     # the synonyms replaced, not doubled
    assert tags.count("route-files") == 1 and tags.count("net-file") == 1
    assert cfg.find("processing/scale").get("value") == "0.5"
    again = load_scenario(variant.sumocfg, bus="bus")   # the variant is itself a valid scenario
    assert again.net_file == scenario.net_file and "bus" in again.vehicles
