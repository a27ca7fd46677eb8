"""XML VTK files of a LAMMPS text dump, for ParaView: ``cdsph vtk <dump> -o DIR``.

Each frame becomes ``DIR/<stem>_<k>.vtu`` (written by meshio): the particles as points (x y z; 0
for a missing z), one vertex cell each, and every other per-atom column of the dump as point data
(``id``, ``type`` and ``i_*`` columns as integers, the rest as float64), plus ``velocity`` (vx vy
vz) as a vector for glyphs. ``DIR/<stem>.pvd`` lists the frames with their times: the dump's
``ITEM: TIME`` (``dump_modify time yes``, the decks' ``-var dump_time 1``) where it has one, else
step x ``dt`` when ``dt`` is given, else the step number (said in a warning). The number of
particles may change from frame to frame (excavation, lost fragments), which MDAnalysis's dump
reader does not allow; a truncated last frame (a run in progress) is left out with a warning.

    from cdsph import vtk
    pvd = vtk.write("qys_roof_45.dump", "vtk/", dt=2.5e-4)
"""

from __future__ import annotations

import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .io import CdsphInputError


@dataclass
class DumpFrame:
    step: int
    time: float | None          # ITEM: TIME, when the dump has it
    box: np.ndarray             # 3 x 2 (lo hi; the bounds line of a triclinic box)
    columns: dict[str, np.ndarray]

    @property
    def n(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0


def read_frames(path: str | Path) -> list[DumpFrame]:
    """Every complete frame of a LAMMPS text dump (dump atom or custom, any columns)."""
    path = Path(path)
    lines = path.read_text().splitlines()
    frames: list[DumpFrame] = []
    i, n_lines = 0, len(lines)
    step, time = None, None
    while i < n_lines:
        item = lines[i].strip()
        if not item:
            i += 1
            continue
        if not item.startswith("ITEM:"):
            raise CdsphInputError(f"{path}: expected a LAMMPS text dump ('ITEM: ...' lines), "
                                  f"found {item[:60]!r} at line {i + 1}")
        key = item[5:].strip()
        try:
            if key == "TIME":
                time = float(lines[i + 1])
                i += 2
            elif key == "UNITS":
                i += 2
            elif key == "TIMESTEP":
                step = int(lines[i + 1])
                i += 2
            elif key == "NUMBER OF ATOMS":
                natoms = int(lines[i + 1])
                i += 2
            elif key.startswith("BOX BOUNDS"):
                box = np.array([[float(v) for v in lines[i + 1 + k].split()[:2]] for k in range(3)])
                i += 4
            elif key.startswith("ATOMS"):
                cols = key.split()[1:]
                block = lines[i + 1:i + 1 + natoms]
                if len(block) < natoms or step is None:
                    raise IndexError
                arr = np.array([r.split() for r in block], dtype=float).reshape(natoms, len(cols))
                frames.append(DumpFrame(step, time, box,
                                        {c: arr[:, k] for k, c in enumerate(cols)}))
                i += 1 + natoms
                step, time = None, None
            else:
                i += 1
        except (IndexError, ValueError, UnboundLocalError):
            if not frames:
                raise CdsphInputError(f"{path}: expected at least one complete frame of a LAMMPS "
                                      "dump, found none (truncated or not a dump)") from None
            warnings.warn(f"{path}: the frame after step {frames[-1].step} is incomplete: read "
                          f"{len(frames)} complete frames")
            break
    if not frames:
        raise CdsphInputError(f"{path}: expected at least one frame of a LAMMPS dump, found none")
    return frames


def _point_data(frame: DumpFrame) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    c = frame.columns
    for names in (("x", "y", "z"), ("xu", "yu", "zu")):
        if names[0] in c and names[1] in c:
            break
    else:
        raise CdsphInputError(f"expected columns x y (z) or xu yu (zu) in the dump, found "
                              f"{' '.join(c)}")
    z = c[names[2]] if names[2] in c else np.zeros(frame.n)
    points = np.column_stack([c[names[0]], c[names[1]], z])
    data = {}
    for name, v in c.items():
        if name in names:
            continue
        if name in ("id", "type", "mol") or name.startswith("i_"):
            data[name] = v.astype(np.int64)
        else:
            data[name] = v.astype(np.float64)
    if all(k in c for k in ("vx", "vy")):
        data["velocity"] = np.column_stack([c["vx"], c["vy"], c.get("vz", np.zeros(frame.n))])
    return points, data


def write(dump: str | Path, outdir: str | Path, dt: float | None = None,
          stem: str | None = None) -> Path:
    """Write ``outdir/<stem>_<k>.vtu`` for each frame of ``dump`` and ``outdir/<stem>.pvd`` (stem:
    the dump's name without its suffix); returns the .pvd's path."""
    import meshio

    dump = Path(dump)
    frames = read_frames(dump)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    stem = stem or dump.stem
    width = max(4, len(str(len(frames) - 1)))
    if any(f.time is None for f in frames) and dt is None:
        warnings.warn(f"{dump} has no ITEM: TIME (dump_modify time yes) and no dt was given: the "
                      ".pvd's times are the step numbers")
    coll = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    sets = ET.SubElement(coll, "Collection")
    for k, fr in enumerate(frames):
        points, data = _point_data(fr)
        cells = [("vertex", np.arange(fr.n, dtype=np.int64).reshape(-1, 1))]
        name = f"{stem}_{k:0{width}d}.vtu"
        meshio.write(outdir / name, meshio.Mesh(points, cells, point_data=data), file_format="vtu")
        t = fr.time if fr.time is not None else (fr.step * dt if dt is not None else fr.step)
        ET.SubElement(sets, "DataSet", timestep=repr(float(t)), group="", part="0", file=name)
    ET.indent(coll)
    pvd = outdir / f"{stem}.pvd"
    ET.ElementTree(coll).write(pvd, xml_declaration=True, encoding="utf-8")
    return pvd
