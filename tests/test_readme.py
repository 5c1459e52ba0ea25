"""What the README documents keeps working: every sub-command and every flag it shows exist.

The README's command lines (``pyjsb-highalpha CMD ... --flag``) are parsed from the file itself,
so a renamed command or option that loses its old spelling fails here.
"""
from __future__ import annotations

import argparse
import importlib
import re
from pathlib import Path

import pytest

from pyjsb_highalpha import ROOT
from pyjsb_highalpha.cli import COMMANDS

README = (ROOT / "README.md").read_text()
LINE = re.compile(r"pyjsb-highalpha ([a-z][a-z-]*)([^\n`|#]*)")


def _documented() -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for cmd, rest in LINE.findall(README):
        if cmd == "highalpha":          # the project name in prose
            continue
        out.setdefault(cmd, set()).update(re.findall(r"(--[a-z][a-z0-9-]*)", rest))
    return out


DOCUMENTED = _documented()


def test_the_readme_shows_the_new_sub_commands():
    for cmd in ("run", "reproduce", "sweep", "bifurcation", "basins", "identify-flight", "fly", "cues"):
        assert cmd in DOCUMENTED, f"README lost the {cmd} command"


@pytest.mark.parametrize("cmd", sorted(DOCUMENTED))
def test_every_documented_sub_command_and_flag_exists(cmd):
    assert cmd in COMMANDS, f"README documents `pyjsb-highalpha {cmd}`, which the CLI does not have"
    module = importlib.import_module(f"pyjsb_highalpha.cli.{COMMANDS[cmd][0]}")
    parser = argparse.ArgumentParser(prog=f"pyjsb-highalpha {cmd}")
    module.add_arguments(parser)
    known = {s for a in parser._actions for s in a.option_strings}
    missing = sorted(DOCUMENTED[cmd] - known)
    assert not missing, f"README shows {', '.join(missing)} for `{cmd}`, which its parser does not accept"


# ---------------------------------------------------------------------------
# durations quoted in tables = the scripts' own <run start end> (issue 20: flat_spin_chute said 60 s, ends at 70 s)
# ---------------------------------------------------------------------------
def _script_length_s(path) -> float:
    from lxml import etree

    run = etree.parse(str(path)).getroot().find("run")
    return float(run.get("end")) - float(run.get("start", "0"))


def _tables(text):
    """Markdown tables of ``text`` as (header cells, rows of cells)."""
    block: list[list[str]] = []
    for line in [*text.splitlines(), ""]:
        if line.startswith("|"):
            block.append([c.strip() for c in line.strip().strip("|").split("|")])
            continue
        if len(block) > 2 and set("".join(block[1])) <= set("-: "):
            yield block[0], block[2:]
        block = []


_SINGLE = re.compile(r"`scripts/([\w/.-]+\.xml)`")
_RANGE = re.compile(r"`scripts/([\w/]*?)(\d+)\.\.\w*?(\d+)`")          # `scripts/training/td01..td11`
_LENGTH = re.compile(r"^(\d+(?:\.\d+)?)(?:\s*[–-]\s*(\d+(?:\.\d+)?))?\s*s$")


def _scripts_of(cell):
    """The scripts a table cell names, each as a list of files: ``scripts/x.xml`` or ``scripts/training/td01..td11``."""
    out = [[ROOT / "scripts" / name] for name in _SINGLE.findall(cell)]
    for prefix, first, last in _RANGE.findall(cell):
        folder, lead = (ROOT / "scripts" / prefix).parent, Path(prefix).name
        numbers = {p: re.match(rf"{re.escape(lead)}(\d+)", p.stem) for p in sorted(folder.glob(f"{lead}*.xml"))}
        out.append([p for p, m in numbers.items() if m and int(first) <= int(m.group(1)) <= int(last)])
    return out


def _quoted_lengths():
    """(document, script cell, length cell, [script files per named script]) of every table with a length column."""
    docs = {"README.md": ROOT / "README.md", **{f"docs/{p.name}": p for p in sorted((ROOT / "docs").glob("*.md"))}}
    for name, path in docs.items():
        for header, rows in _tables(path.read_text()):
            cols = [i for i, h in enumerate(header) if h.lower() in ("length", "duration")]
            if not cols or "script" not in header[0].lower():
                continue
            for row in rows:
                scripts = _scripts_of(row[0])
                if scripts:
                    yield name, row[0], row[cols[0]], scripts


QUOTED = list(_quoted_lengths())


def test_the_scripts_tables_quote_lengths():
    """The README's and docs/scenarios.md's scripts tables have a length column that this test reads."""
    docs = {d for d, *_ in QUOTED}
    assert {"README.md", "docs/scenarios.md"} <= docs
    assert any("flat_spin_chute" in cell for _, cell, _, _ in QUOTED)


@pytest.mark.parametrize("doc, cell, length, scripts", QUOTED, ids=[f"{d}:{c}" for d, c, _, _ in QUOTED])
def test_quoted_script_lengths_are_the_scripts_own(doc, cell, length, scripts):
    quoted = [_LENGTH.match(part.strip()) for part in length.split(",")]
    assert all(quoted), f"{doc}: {cell}: length {length!r} is not 'N s', 'N-M s' or 'N s, M s'"
    if len(quoted) == len(scripts):                       # one length per named script
        pairs = zip(quoted, scripts)
    else:                                                 # one range over all of them
        assert len(quoted) == 1, f"{doc}: {cell}: {len(quoted)} lengths for {len(scripts)} scripts"
        pairs = [(quoted[0], [p for group in scripts for p in group])]
    for m, files in pairs:
        assert files and all(p.is_file() for p in files), f"{doc}: {cell}: no such script {files}"
        actual = sorted(_script_length_s(p) for p in files)
        lo, hi = float(m.group(1)), float(m.group(2) or m.group(1))
        assert (actual[0], actual[-1]) == (lo, hi), \
            f"{doc}: {cell} quoted as {length}, the script(s) run {actual[0]:g}..{actual[-1]:g} s"
