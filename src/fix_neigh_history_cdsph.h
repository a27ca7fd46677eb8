/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: fix neigh/history on sph/dp-contact's own contact list
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY/CDSPH,FixNeighHistoryCDSPH);
// clang-format on
#else

#ifndef LMP_FIX_NEIGH_HISTORY_CDSPH_H
#define LMP_FIX_NEIGH_HISTORY_CDSPH_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

// The GRANULAR package's fix neigh/history (internal, created by pair sph/dp-contact) with one
// step added: after each neighbour build, before the history is mapped onto the new list, the
// pair trims its contact list (the pairs of LAMMPS' list within the contact range + skin) from
// the list LAMMPS built. The history is then kept for contact candidates only, not for every
// neighbour of the hybrid master list.
class FixNeighHistoryCDSPH : public FixNeighHistory {
 public:
  FixNeighHistoryCDSPH(class LAMMPS *lmp, int narg, char **arg) : FixNeighHistory(lmp, narg, arg) {}
  void post_neighbor() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
