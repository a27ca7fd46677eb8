"""The documentation (issue 19): every relative link of README.md, docs/*.md and the deck folders'
README.md resolves to a file or folder of the repository and every #anchor to a heading of its
target (GitHub's slugs); the index, the decks page, the Python API page and every style page are
reachable from README.md; every style page has LAMMPS's layout (Syntax, Examples, Description,
Restrictions, Related commands, Default, in that order) and every style has one; the Python API
page names exactly the package's public functions and classes; docs/decks.md's run-and-read
table covers every deck and names only real cdsph commands; the reference logs beside the decks
(log.<date>.<deck>.g++.<np>) still echo their decks, every fast deck has one and every other deck
is named in its folder's README; the example script loads, plots and reads a tiny run."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from conftest import ROOT

DOCS = ROOT / "docs"
PAGES = sorted([ROOT / "README.md", *DOCS.glob("*.md"),
                *(ROOT / "lammps-inputs").glob("*/README.md")])
INPUTS = ROOT / "lammps-inputs"
DECKS = sorted(INPUTS.glob("*/*.in"))
STYLE_PAGES = sorted([*DOCS.glob("pair_sph_*.md"), *DOCS.glob("fix_cdsph_*.md"),
                      *DOCS.glob("compute_*.md"), DOCS / "cdsph_timestep.md",
                      DOCS / "cdsph_bands.md"])
LAYOUT = ["Syntax", "Examples", "Description", "Restrictions", "Related commands", "Default"]

FENCE = re.compile(r"^\s*(```|~~~)")
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def prose_lines(text: str):
    """(line number, line) of the Markdown outside fenced and indented code blocks, with inline
    code spans blanked (links inside code are not links)."""
    fenced = False
    prev_blank = True
    in_indented = False
    for n, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if fenced:
            continue
        blank = not line.strip()
        if line.startswith(("    ", "\t")) and (prev_blank or in_indented) and not blank:
            # an indented code block starts after a blank line (list continuations are
            # indented too, but follow a non-blank line)
            in_indented = True
            prev_blank = False
            continue
        if not blank:
            in_indented = False
        prev_blank = blank
        yield n, re.sub(r"`[^`]*`", lambda m: " " * len(m.group(0)), line)


def slug(heading: str) -> str:
    """GitHub's anchor of a heading: its text (links by their text, code by its content, no
    emphasis marks), lower case, everything but letters, digits, spaces, '-' and '_' removed,
    spaces to '-'."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)
    text = text.replace("`", "")
    text = re.sub(r"(\*\*|__|\*)", "", text)
    text = re.sub(r"<[^>]+>", "", text)
    text = text.strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path: Path) -> set[str]:
    """The anchors of a Markdown file's headings, GitHub's way (repeats get -1, -2, ...)."""
    seen: dict[str, int] = {}
    out = set()
    fenced = False
    for line in path.read_text().splitlines():
        if FENCE.match(line):
            fenced = not fenced
            continue
        m = None if fenced else HEADING.match(line)
        if not m:
            continue
        s = slug(m.group(2))
        k = seen.get(s, 0)
        out.add(s if k == 0 else f"{s}-{k}")
        seen[s] = k + 1
    return out


def links(path: Path):
    """(line number, target) of the relative links of a page (not http(s):, mailto:)."""
    for n, line in prose_lines(path.read_text()):
        for m in LINK.finditer(line):
            target = m.group(1)
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                continue
            yield n, target


def broken_links(path: Path) -> list[str]:
    bad = []
    for n, target in links(path):
        file, _, frag = target.partition("#")
        dest = (path.parent / file).resolve() if file else path
        where = f"{path.relative_to(ROOT)}:{n}: {target}"
        if not dest.exists():
            bad.append(f"{where}: no such file")
        elif not dest.is_relative_to(ROOT):
            bad.append(f"{where}: outside the repository")
        elif frag:
            if dest.suffix != ".md" or dest.is_dir():
                bad.append(f"{where}: an anchor into a file that is not Markdown")
            elif frag not in anchors(dest):
                bad.append(f"{where}: no heading with anchor #{frag} in {dest.name}")
    return bad


def test_slugs_are_githubs():
    assert slug("Multi-resolution (issue 16; pytest tests/test_multires.py, about 10 s)") == \
        "multi-resolution-issue-16-pytest-teststest_multirespy-about-10-s"
    assert slug("Coupling with rock (paper Sec. 2.3)") == "coupling-with-rock-paper-sec-23"
    assert slug("The `cdsph` command") == "the-cdsph-command"
    assert slug("UCS: homogeneous and intact") == "ucs-homogeneous-and-intact"


def test_the_checker_finds_a_broken_link(tmp_path, monkeypatch):
    """A missing file, a missing anchor and a link outside the repository are each found; code
    is not read as a link."""
    page = ROOT / "docs" / "_test_links.md"
    page.write_text("# Top\n\n[a](missing.md) [b](index.md#nowhere) [c](#top) [d](../../x.md)\n"
                    "`[e](not-a-link.md)`\n\n    [f](code-block.md)\n")
    try:
        bad = broken_links(page)
    finally:
        page.unlink()
    assert len(bad) == 3, bad
    assert "no such file" in bad[0] and "#nowhere" in bad[1]


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(ROOT)))
def test_relative_links_resolve(page):
    assert broken_links(page) == []


def test_index_decks_and_style_pages_are_reachable_from_the_readme():
    """Following the relative links from README.md reaches docs/index.md, docs/decks.md, the
    Python API page and every style page."""
    seen, todo = set(), [ROOT / "README.md"]
    while todo:
        page = todo.pop()
        if page in seen or page.suffix != ".md" or not page.exists():
            continue
        seen.add(page)
        for _, target in links(page):
            file = target.partition("#")[0]
            if file:
                todo.append((page.parent / file).resolve())
    want = {DOCS / "index.md", DOCS / "decks.md", DOCS / "python_api.md", *STYLE_PAGES}
    assert not want - seen, sorted(str(p.relative_to(ROOT)) for p in want - seen)


@pytest.mark.parametrize("page", STYLE_PAGES, ids=lambda p: p.name)
def test_style_page_has_the_lammps_layout(page):
    """The six sections of a LAMMPS style page as '## ' headings, in LAMMPS's order (others, e.g.
    'Output info', may stand between them)."""
    heads = [m.group(2) for _, line in prose_lines(page.read_text())
             if (m := HEADING.match(line)) and m.group(1) == "##"]
    assert [h for h in heads if h in LAYOUT] == LAYOUT, heads


def test_every_style_has_a_page():
    """Each style of src/ (its PairStyle, FixStyle, ComputeStyle or CommandStyle line, what
    LAMMPS's RegisterStyles reads) has its page, docs/<kind>_<name>.md (a command: <name>.md).
    An internal style (upper case, as LAMMPS' NEIGH_HISTORY: created by another style, never in
    an input) is described on the page of the style that creates it."""
    found = []
    pages = " ".join(p.read_text() for p in STYLE_PAGES)
    for h in sorted((ROOT / "src").glob("*.h")):
        for kind, name in re.findall(r"^(Pair|Fix|Compute|Command)Style\(([^,]+),",
                                     h.read_text(), re.M):
            if name.strip().isupper():
                assert f"`{name.strip()}`" in pages, name
                continue
            stem = name.strip().replace("/", "_").replace("-", "_")
            kind = kind.lower()
            found.append(DOCS / (f"{stem}.md" if kind == "command" else f"{kind}_{stem}.md"))
    assert len(found) >= 10
    assert [p for p in found if p not in STYLE_PAGES] == []


def test_python_api_page_lists_the_public_names():
    """docs/python_api.md (scripts/python_api.py) names every public function and class of each
    cdsph module, and nothing else; rerun the script when this fails."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("python_api", ROOT / "scripts" / "python_api.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    want = {(m.__name__, name) for m in gen.modules() for name, _ in gen.public(m)}
    have, module = set(), None
    for line in (DOCS / "python_api.md").read_text().splitlines():
        if line.startswith("## cdsph."):
            module = line[3:].strip()
        elif (m := re.match(r"^\| (?:class )?`(\w+)\(", line)):
            have.add((module, m.group(1)))
    assert sorted(want - have) == [] and sorted(have - want) == [], \
        "docs/python_api.md is out of date: run .venv/bin/python scripts/python_api.py"


def test_example_read_run_loads_and_plots_a_tiny_run(tmp_path):
    """docs/example_read_run.py on the sliding block run for 0.05 s: the table, the dump (three
    frames) through cdsph.io and MDAnalysis, and the figure."""
    import subprocess
    import sys

    from conftest import BENCH, run_lmp

    run_lmp(BENCH / "sliding_block.in", tmp_path,
            {"out": tmp_path / "s", "t_end": 0.05, "t_dump": 0.025})
    png = tmp_path / "s.png"
    r = subprocess.run([sys.executable, str(DOCS / "example_read_run.py"), str(tmp_path / "s"),
                        "-o", str(png)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "columns time s_block v_block" in r.stdout
    assert "dump: 3 frames" in r.stdout and "MDAnalysis: " in r.stdout
    assert png.stat().st_size > 10000 and not r.stderr.strip(), r.stderr


def _expand(name: str) -> list[str]:
    """'qys_<roof|bottom>_<0|30>.in' -> the four names (a deck pattern of the decks table)."""
    m = re.search(r"<([^<>]+)>", name)
    if not m:
        return [name]
    return [x for alt in m.group(1).split("|")
            for x in _expand(name[:m.start()] + alt + name[m.end():])]


def run_and_read_rows() -> list[list[str]]:
    text = (DOCS / "decks.md").read_text()
    sec = text.split("## Run and read", 1)[1].split("\n## ", 1)[0]
    rows = []
    for line in sec.splitlines():
        if line.startswith("| `"):
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip().strip("|"))]
            rows.append([c.replace("\\|", "|") for c in cells])
    return rows


def test_run_and_read_table_covers_every_deck():
    """Each deck of lammps-inputs/*/ has its row (by name, or by a <a|b> pattern), and nothing
    else: a row of a deck that is gone fails."""
    listed = set()
    for row in run_and_read_rows():
        for name in _expand(row[0].strip("`")):
            path = (INPUTS / "benchmarks" / name).resolve()
            assert path.exists(), f"docs/decks.md's run-and-read table lists {name}: no such deck"
            listed.add(path)
    assert [str(d.relative_to(ROOT)) for d in DECKS if d.resolve() not in listed] == []


def test_run_and_read_table_names_real_commands():
    """Every 'cdsph <command>' of the table is a subcommand of the cdsph CLI."""
    from cdsph import cli

    sub = next(a for a in cli.build_parser()._actions if a.__class__.__name__ == "_SubParsersAction")
    found = {c for row in run_and_read_rows() for c in re.findall(r"cdsph (\w[\w-]*)", " ".join(row))}
    assert found and found <= set(sub.choices), found - set(sub.choices)


LOG = re.compile(r"^log\.(\d{2}[A-Z][a-z]{2}\d{2})\.(.+)\.g\+\+\.(\d+)$")


def reference_logs() -> list[Path]:
    return sorted(p for p in INPUTS.glob("*/log.*") if LOG.match(p.name))


def deck_lines(path: Path) -> list[str]:
    """A deck's lines as LAMMPS reads and echoes them: a line ending in '&' continues on the next
    (the '&' removed, the next line appended as it is)."""
    out, cur = [], None
    for line in path.read_text().splitlines():
        line = line if cur is None else cur + line
        cur = None
        if line.rstrip().endswith("&"):
            cur = line.rstrip()[:-1]
            continue
        out.append(line)
    return out + ([cur] if cur is not None else [])


def test_reference_logs_echo_their_decks():
    """Each log.<date>.<deck>.g++.<np> lies beside <deck>.in, finished (LAMMPS's 'Total wall
    time'), and has every line of the deck as LAMMPS echoes it: a deck changed since its log was
    made fails (remake it: bash scripts/reference_logs.sh <deck>)."""
    logs = reference_logs()
    assert len(logs) >= 15
    for log in logs:
        _, deck, _ = LOG.match(log.name).groups()
        src = log.parent / f"{deck}.in"
        assert src.exists(), f"{log.relative_to(ROOT)}: no deck {src.name} beside it"
        text = log.read_text()
        assert "Total wall time:" in text, f"{log.relative_to(ROOT)} did not finish"
        echoed = {ln.rstrip() for ln in text.splitlines()}
        stale = [ln for ln in deck_lines(src) if ln.strip() and ln.rstrip() not in echoed]
        assert not stale, (f"{log.relative_to(ROOT)} is older than {src.name} (first changed line: "
                           f"{stale[0]!r}): run bash scripts/reference_logs.sh {deck}")


def test_every_deck_has_a_log_or_a_readme_line():
    """The fast decks (scripts/reference_logs.sh's list) each have a log; every other deck is
    named in its folder's README.md (which says how to get its numbers)."""
    script = (ROOT / "scripts" / "reference_logs.sh").read_text()
    fast = set(re.findall(r'^  "(\w+) (\w+) \d+ ', script, re.M))
    logged = {(LOG.match(p.name).group(2), p.parent.name) for p in reference_logs()}
    assert sorted(fast - logged) == [], "fast decks without a log: run bash scripts/reference_logs.sh"
    for deck in DECKS:
        if (deck.stem, deck.parent.name) in logged:
            continue
        readme = deck.parent / "README.md"
        text = readme.read_text() if readme.exists() else ""
        named = deck.name in text or any(deck.name in _expand(m) for m in
                                         re.findall(r"`([\w<>|]+\.in)`", text))
        assert named, f"{deck.relative_to(ROOT)}: no reference log and not in {readme.name}"
