"""Post-processing for CDSPH for LAMMPS, by layer: readers (io), formulas (physics), published
references (reference), launching LAMMPS (launch), per-scene analysis (metrics, rock, contact, fsi,
qys), drivers that run decks (calibration, tradeoff, stability, sweep), figures (plots), the QYS
report (report) and the ``cdsph`` command (cli)."""

__version__ = "0.1.0"
