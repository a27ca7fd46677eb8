"""Write docs/python_api.md: every public function and class of the cdsph Python package (defined
in its module, name without a leading underscore), with its arguments and the first sentence of
its docstring, module by module. Run after changing the package's API:

    .venv/bin/python scripts/python_api.py            # rewrites docs/python_api.md
    .venv/bin/python scripts/python_api.py --check    # status 1 if the page is out of date

tests/test_docs.py checks that the page lists exactly the package's public names.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib
import inspect
import pkgutil
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAGE = ROOT / "docs" / "python_api.md"

# the few public names without a docstring: their line, by hand
MANUAL = {
    "cdsph.calibration.write_calibration": "Write a Calibration, with its modulus and UCS errors, "
                                           "to a JSON file; returns the path.",
    "cdsph.contact.stick": "The stick case's travel, travel after t_settle and largest late speed "
                           "from a sliding_block_stick.in table.",
    "cdsph.fsi.strength": "Peak stress, its strain and the crack counts there of a hydrofrac "
                          "table (the first peak within the window).",
    "cdsph.qys.rank": "QYS results sorted by risk, lowest first.",
    "cdsph.tradeoff.save": "Add or replace the runs of each scene in a JSON file; returns the "
                           "path.",
    "cdsph.tradeoff.load": "The runs of one scene from a JSON file written by save.",
}

ABBREV = re.compile(r"\b(e\.g|i\.e|etc|cf|vs|Eq|Eqs|Sec|Fig|Figs|al|approx|No)\.$")


def first_sentence(doc: str) -> str:
    """The docstring's first sentence on one line (up to the first '. ' that does not end an
    abbreviation, or the first blank line), Markdown-safe for a table cell."""
    para = doc.strip().split("\n\n")[0]
    text = " ".join(para.split())
    out = text
    for m in re.finditer(r"\.(\s|$)", text):
        head = text[:m.start() + 1]
        if ABBREV.search(head):
            continue
        out = head
        break
    if len(out) > 220:
        out = out[:217].rsplit(" ", 1)[0] + " ..."
    return out.replace("|", "\\|")


def arguments(obj) -> str:
    """(a, b=1, *, c=None) without annotations; long defaults as '...'."""
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return "(...)"
    parts, star = [], False
    for p in sig.parameters.values():
        if p.name == "self":
            continue
        if p.kind is p.KEYWORD_ONLY and not star:
            parts.append("*")
            star = True
        name = {p.VAR_POSITIONAL: "*", p.VAR_KEYWORD: "**"}.get(p.kind, "") + p.name
        if p.kind is p.VAR_POSITIONAL:
            star = True
        if p.default is not p.empty:
            d = repr(p.default)
            name += "=" + (d if len(d) <= 24 else "...")
        parts.append(name)
    return "(" + ", ".join(parts) + ")"


def public(mod):
    for name, obj in vars(mod).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
            continue
        if inspect.isfunction(obj) or inspect.isclass(obj):
            yield name, obj


def modules():
    import cdsph

    for info in sorted(pkgutil.iter_modules(cdsph.__path__), key=lambda m: m.name):
        if not info.name.startswith("_"):
            yield importlib.import_module(f"cdsph.{info.name}")


def render() -> str:
    import cdsph

    lines = [
        "# Python API",
        "",
        "The package `cdsph` (`python/cdsph`, installed into `.venv` by `scripts/setup.sh`; "
        "[build](build.md)): readers, formulas, the LAMMPS launcher, per-scene analysis, "
        "drivers, figures and the `cdsph` command. Below, every public function and class "
        "of each module with the first sentence of its docstring (`help(cdsph.io.read_dat)` "
        "gives the whole). Written by `scripts/python_api.py` from the docstrings; "
        "`tests/test_docs.py` checks that it lists exactly the package's public names. An "
        "example that loads a run and plots it: [example_read_run.py](example_read_run.py).",
        "",
        first_sentence(inspect.getdoc(cdsph) or ""),
        "",
    ]
    for mod in modules():
        short = mod.__name__.split(".", 1)[1]
        lines += [f"## cdsph.{short}", "", first_sentence(inspect.getdoc(mod) or ""), ""]
        items = list(public(mod))
        if not items:
            continue
        lines += ["| name | what |", "|---|---|"]
        for name, obj in items:
            full = f"{mod.__name__}.{name}"
            doc = inspect.getdoc(obj) if obj.__doc__ else None
            if inspect.isclass(obj) and doc and doc.startswith(f"{name}("):
                doc = None    # the dataclass default "Name(a, b, ...)"
            what = MANUAL.get(full) or (first_sentence(doc) if doc else "")
            if not what and dataclasses.is_dataclass(obj):
                what = "A record of " + ", ".join(f"`{f.name}`" for f in dataclasses.fields(obj)) + "."
            if not what:
                raise SystemExit(f"{full} has no docstring: give it one, or a line in MANUAL")
            kind = "class " if inspect.isclass(obj) else ""
            lines.append(f"| {kind}`{name}{arguments(obj)}` | {what} |")
        lines.append("")
    return "\n".join(lines).rstrip("\n") + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="only compare; status 1 if it differs")
    args = ap.parse_args(argv)
    text = render()
    if args.check:
        same = PAGE.exists() and PAGE.read_text() == text
        print(f"{PAGE}: {'up to date' if same else 'out of date: run scripts/python_api.py'}")
        return 0 if same else 1
    PAGE.write_text(text)
    print("wrote", PAGE)
    return 0


if __name__ == "__main__":
    sys.exit(main())
