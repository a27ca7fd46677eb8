/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: fix neigh/history on sph/dp-contact's own contact list
------------------------------------------------------------------------- */

#include "fix_neigh_history_cdsph.h"

#include "pair_sph_dp_contact.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void FixNeighHistoryCDSPH::post_neighbor()
{
  // setup_post_neighbor() calls this too: the first list of a run is trimmed as well
  auto *contact = dynamic_cast<PairSPHDPContact *>(pair);
  if (contact) contact->trim_list();
  FixNeighHistory::post_neighbor();
}
