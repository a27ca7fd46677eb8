/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: command cdsph/bands, particles of several spacings in one region
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(cdsph/bands,CDSPHBands);
// clang-format on
#else

#ifndef LMP_CDSPH_BANDS_H
#define LMP_CDSPH_BANDS_H

#include "command.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class CDSPHBands : public Command {
 public:
  CDSPHBands(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

  // one axis-aligned box (the windows, and the windows grown by each shell)
  struct Box {
    double lo[3], hi[3];
  };

  // one band: its spacing, atom type, and which boxes bound it (inside `inner` excluded,
  // inside `outer` required; outer empty = the whole fill region)
  struct Band {
    double spacing;
    int type;
    std::string name;
    const std::vector<Box> *inner, *outer;
  };

 private:
  int dim = 2;
  class Region *fill = nullptr;
  double sublo[3], subhi[3];

  void parse(int, char **, double &, int &, double &, int &, double &,
             std::vector<class Region *> &, std::vector<std::pair<double, int>> &);
  bool inside(const std::vector<Box> &, const double *) const;
  bigint add_band(const Band &);
  void set_subdomain();
};

}    // namespace LAMMPS_NS

#endif
#endif
