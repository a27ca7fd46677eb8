/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: command cdsph/timestep, the one time-step rule
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(cdsph/timestep,CDSPHTimestep);
// clang-format on
#else

#ifndef LMP_CDSPH_TIMESTEP_H
#define LMP_CDSPH_TIMESTEP_H

#include "command.h"

namespace LAMMPS_NS {

class CDSPHTimestep : public Command {
 public:
  CDSPHTimestep(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
