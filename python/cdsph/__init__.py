"""Post-processing for CDSPH for LAMMPS (readers, references, metrics, plots)."""

__version__ = "0.1.0"
