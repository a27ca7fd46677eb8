# -var excavation gradual -var t_release T (qys_scene.inc, docs/qys.md): the tunnel's rock is
# deleted at t = 0 and the forces it exerted on the rock that stays are applied in its place and
# ramped down, F_i (1 - lambda(t)), lambda = min(t/T, 1): the stress-release (lambda) method of
# the convergence-confinement analysis, and what Abaqus does when it removes elements (the forces
# of the removed region on the remaining mesh are stored and ramped to zero over the step).
# F_i is the force on particle i with the core present minus the force without it, both from a
# `run 0` at the end of the in-situ phase (fracture still off, drag already removed); with
# lambda = 0 every particle feels the force it felt before the deletion, so nothing moves.
run             0 post no
fix             core_f0 rock store/state 0 fx fy
include         qys_dig.inc
run             0 post no
fix             core_f1 rock store/state 0 fx fy
variable        lambda equal ternary(time<${t_release},time/${t_release},1.0)
variable        core_fx atom (1.0-v_lambda)*(f_core_f0[1]-f_core_f1[1])
variable        core_fy atom (1.0-v_lambda)*(f_core_f0[2]-f_core_f1[2])
fix             release rock addforce v_core_fx v_core_fy 0.0
print           "QYS gradual excavation: the forces of the core on the rock released as (1 - lambda), lambda = min(t/${t_release} s, 1)"
