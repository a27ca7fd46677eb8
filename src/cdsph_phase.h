/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: particle phases and who interacts with whom (the paper's psi, Eqs. 7-8).

   Every particle carries a phase in the per-atom integer i_phase (fix property/atom):
     WATER     weakly compressible SPH water              (pair sph/fluid-lj)
     ROCK      intact rock particle, IP                   (pair sph/rock-damage)
     DP        discontinuous (cracked) rock particle      (pair sph/dp-contact, Eq. 18 with water)
     BOUNDARY  fixed wall particle                        (wall of the water, contact partner)
   The interaction table, one function per pair style:
     kernel bond (sph/rock-damage)  ROCK-ROCK only: psi = 1 between IPs, 0 once either cracked
     contact (sph/dp-contact)       any pair with a DP but none with water; ROCK-BOUNDARY with
                                    'walls yes'
     water (sph/fluid-lj)           water-water SPH; water-ROCK and water-BOUNDARY pressure
                                    coupling (Eqs. 16-17); water-DP repulsion (Eq. 18) or pressure
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_PHASE_H
#define LMP_CDSPH_PHASE_H

namespace LAMMPS_NS {
namespace CDSPH {

  enum Phase { WATER = 0, ROCK = 1, DP = 2, BOUNDARY = 3, NPHASE = 4 };

  constexpr bool valid_phase(int p)
  {
    return p >= 0 && p < NPHASE;
  }

  inline const char *phase_name(int p)
  {
    static const char *names[] = {"water", "rock (IP)", "discontinuous (DP)", "boundary"};
    return valid_phase(p) ? names[p] : "unknown";
  }

  // psi of Eqs. 7-8: the SPH kernel bond of the rock exists between two intact particles only
  constexpr bool kernel_bonded(int pi, int pj)
  {
    return pi == ROCK && pj == ROCK;
  }

  // pairs that can touch in sph/dp-contact: anything with a DP, and rock on boundary particles
  // with 'walls yes'; never water
  constexpr bool contact_partners(int pi, int pj, bool walls)
  {
    return (pi == WATER || pj == WATER) ? false
        : (pi == DP || pj == DP)        ? true
        : !walls                        ? false
                 : ((pi == BOUNDARY && pj == ROCK) || (pi == ROCK && pj == BOUNDARY));
  }

  // what a particle is for the water pair style
  enum WaterRole { WATER_R = 0, SOLID_R = 1, REPEL_R = 2, SKIP_R = 3 };
  enum WaterDPMode { DP_NONE = 0, DP_REPULSION = 1, DP_PRESSURE = 2 };

  // ip_pressure: IPs pressure-coupled (Eqs. 16-17) or skipped; dp_mode: DP_* above
  constexpr int water_role(int p, bool ip_pressure, int dp_mode)
  {
    return p == WATER   ? WATER_R
        : p == BOUNDARY ? SOLID_R
        : p == ROCK     ? (ip_pressure ? SOLID_R : SKIP_R)
        : p == DP
        ? (dp_mode == DP_PRESSURE ? SOLID_R : (dp_mode == DP_REPULSION ? REPEL_R : SKIP_R))
        : SKIP_R;
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
