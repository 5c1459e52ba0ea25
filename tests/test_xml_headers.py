"""Every aircraft, system and engine XML file carries a JSBSim ``<fileheader>``.

Checked for every ``*.xml`` under ``aircraft/``, ``systems/``, ``engine/`` and
``tests/aircraft/`` (generated files included: their converter writes the
header): author, licence (``licenseName``/``licenseURL`` attributes, as in
JSBSim's own aircraft), description and at least one complete
``<reference>``; files built on a source cite it.  JSBSim accepts the element
everywhere: stock ``jsbsim`` loads and flies the complete f16ha, and every
initial-condition file with its header still sets its state.
"""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import jsbsim
import pytest
from lxml import etree

from pyjsb_highalpha.core.paths import ROOT

TESTS = Path(__file__).parent
FOLDERS = [ROOT / "aircraft", ROOT / "systems", ROOT / "engine", TESTS / "aircraft"]
FILES = sorted(p for d in FOLDERS for p in d.rglob("*.xml"))
#: the package's licence (pyproject.toml, ``license = { text = "..." }``): the XML files carry the same
LICENSE = re.search(r'^license\s*=\s*\{\s*text\s*=\s*"([^"]+)"', (ROOT / "pyproject.toml").read_text(), re.M).group(1)


def _id(p: Path) -> str:
    return str(p.relative_to(ROOT if ROOT in p.parents else TESTS.parent))


def _header(path: Path):
    root = etree.parse(str(path)).getroot()
    heads = root.findall("fileheader")
    assert len(heads) == 1, f"{path}: {len(heads)} <fileheader> elements directly under <{root.tag}>"
    return heads[0]


def test_the_file_list_is_complete():
    names = {_id(p) for p in FILES}
    for must in ("aircraft/f16ha/f16ha.xml", "aircraft/f16ha/f16ha-aero.xml", "aircraft/f16ha/gear.xml",
                 "aircraft/f16ha/propulsion.xml", "aircraft/f16ha/external-reactions.xml", "aircraft/f16ha/init_cobra.xml", "aircraft/f16ha/init_cobra_9g.xml",
                 "aircraft/f16ha/Systems/f100-engine.xml", "aircraft/f16ha/Systems/fcs-f16ha-params.xml",
                 "systems/fcs-highalpha.xml", "systems/spin-recovery.xml", "systems/turbulence.xml",
                 "engine/f100-f16ha.xml", "engine/direct.xml", "tests/aircraft/gk-tripod/gk-tripod.xml",
                 "tests/aircraft/chute-tripod/external-reactions.xml", "tests/aircraft/sprs-tripod/sprs-tripod.xml"):
        assert must in names, must
    assert len(FILES) >= 26


@pytest.mark.parametrize("path", FILES, ids=_id)
def test_fileheader_has_author_license_description_and_references(path):
    h = _header(path)
    assert h.findtext("author", "").strip(), f"{path}: no <author>"
    lic = h.findall("license")
    assert len(lic) == 1, f"{path}: no <license>"
    assert lic[0].get("licenseName") == LICENSE, f"{path}: licence {lic[0].get('licenseName')!r}"
    assert lic[0].get("licenseURL", "").startswith("https://"), f"{path}: no licenseURL"
    assert len(h.findtext("description", "").strip()) > 20, f"{path}: no <description>"
    refs = h.findall("reference")
    assert refs, f"{path}: no <reference>"
    for r in refs:
        for attr in ("refID", "author", "title", "date"):
            assert r.get(attr, "").strip(), f"{path}: <reference> without {attr}"


#: files built on a source must cite it (refID)
CITES = {
    "aircraft/f16ha/f16ha.xml": {"NASA TP-1538", "UMN F-16", "ISBN 0-471-37145-9", "TsAGI 2001"},
    "aircraft/f16ha/f16ha-aero.xml": {"NASA TP-1538", "UMN F-16", "TsAGI 2001", "GK 1994"},
    "aircraft/f16ha/Systems/fcs-f16ha-params.xml": {"NASA TP-1538", "UMN F-16", "ISBN 0-471-37145-9"},
    "aircraft/f16ha/Systems/f100-engine.xml": {"ISBN 0-471-37145-9"},
    "engine/f100-f16ha.xml": {"ISBN 0-471-37145-9"},
    "aircraft/f16ha/propulsion.xml": {"ISBN 0-471-37145-9"},
    "systems/fcs-highalpha.xml": {"NASA TP-1538", "ISBN 0-471-37145-9"},
    "systems/spin-recovery.xml": {"TsAGI 2001"},
    "systems/antispin-chute.xml": {"TsAGI 2001"},
    "aircraft/f16ha/init_cobra.xml": {"TsAGI 2001"},
    "aircraft/f16ha/init_cobra_9g.xml": {"TsAGI 2001"},
    "tests/aircraft/gk-tripod/gk-tripod.xml": {"GK 1994", "TsAGI 2001"},
}


@pytest.mark.parametrize("rel", sorted(CITES))
def test_files_cite_their_sources(rel):
    base = TESTS.parent if rel.startswith("tests/") else ROOT
    got = {r.get("refID") for r in _header(base / rel).findall("reference")}
    assert CITES[rel] <= got, f"{rel}: missing {sorted(CITES[rel] - got)}"


def test_the_same_source_is_cited_the_same_way():
    """One spelling per refID (author and date) across all files."""
    seen = {}
    for path in FILES:
        for r in _header(path).findall("reference"):
            key = r.get("refID")
            if key == "None":
                continue
            val = (r.get("author"), r.get("date"))
            assert seen.setdefault(key, (val, path))[0] == val, f"{key}: {val} in {path} vs {seen[key]}"


def _stock_jsbsim() -> Path:
    exe = Path(sys.executable).with_name("jsbsim")
    assert exe.is_file(), f"the jsbsim command of the jsbsim wheel is not beside {sys.executable}"
    return exe


def test_stock_jsbsim_loads_every_f16ha_file_with_its_header(tmp_path):
    script = tmp_path / "s.xml"
    script.write_text('<?xml version="1.0"?>\n<runscript name="headers">\n'
                      ' <use aircraft="f16ha" initialize="init_15k_500fps"/>\n'
                      ' <run start="0" end="1" dt="0.008333333333333333">\n'
                      '  <property value="0.3"> fcs/throttle-cmd-norm </property>\n'
                      ' </run>\n</runscript>\n')
    out = subprocess.run([str(_stock_jsbsim()), f"--root={ROOT}", f"--script={script}"], capture_output=True,
                         text=True, timeout=120)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text[-3000:]
    assert "fileheader element has problems" not in text
    assert "Unknown" not in text
    # every sub-file was read: the engine, thruster, gear, chute and systems report themselves
    for marker in ("Engine Name: F100-f16ha", "BOGEY NOSE", "chute", "f100-engine", "spin-recovery",
                   "Model Author:  pyjsb-highalpha developers"):
        assert marker in text, marker


@pytest.mark.parametrize("init, prop, expected", [
    ("init_15k_500fps", "ic/h-agl-ft", 15000.0), ("init_15k_500fps", "ic/vt-fps", 500.0),
    ("init_cobra", "ic/h-agl-ft", 1423.0), ("init_cobra", "ic/mach", 0.49), ("init_cobra", "ic/psi-true-deg", 90.0),
    ("init_cobra_9g", "ic/h-agl-ft", 1423.0), ("init_cobra_9g", "ic/mach", 0.40), ("init_cobra_9g", "ic/psi-true-deg", 90.0),
    ("init_deep_stall", "ic/h-agl-ft", 25000.0), ("init_flat_spin", "ic/h-agl-ft", 40000.0),
    ("init_flat_spin", "ic/alpha-deg", 7.0), ("init_runway", "ic/psi-true-deg", 120.0),
    ("init_runway", "ic/h-agl-ft", 4.7),
])
def test_initial_conditions_with_header_still_set_the_state(init, prop, expected):
    fdm = jsbsim.FGFDMExec(str(ROOT), None)
    fdm.set_debug_level(0)
    assert fdm.load_model("f16ha")
    assert fdm.load_ic(init, True)
    assert fdm[prop] == pytest.approx(expected, rel=1e-9, abs=1e-6)
