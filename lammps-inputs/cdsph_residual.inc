# The per-atom state of fix cdsph/fracture ... mode softening residual incremental (include after
# cdsph_state.inc): d2_dres, 7 columns per atom, the part Delta (6: xx yy zz xy xz yz, Pa) of the
# effective stress that a damaged particle's crack has taken, and the energy its returns have
# dissipated (J; J per m of thickness in 2D). docs/fix_cdsph_fracture.md
fix             state_residual all property/atom d2_dres 7 ghost yes
