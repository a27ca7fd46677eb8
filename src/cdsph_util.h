/* -*- c++ -*- ----------------------------------------------------------
   CDSPH for LAMMPS: what every style of the package shares besides the physics: the view of
   LAMMPS' x, v, f arrays, per-atom state lookup (fix property/atom) and restart I/O of per type
   pair coefficients. The physics lives in cdsph_kernels.h, cdsph_materials.h, cdsph_phase.h,
   cdsph_rock_terms.h, cdsph_fluid_terms.h, cdsph_contact.h and cdsph_strength.h.
------------------------------------------------------------------------- */

#ifndef LMP_CDSPH_UTIL_H
#define LMP_CDSPH_UTIL_H

#include "atom.h"
#include "cdsph_kernels.h"
#include "cdsph_materials.h"
#include "cdsph_phase.h"
#include "error.h"
#include "utils.h"

#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <mpi.h>
#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace CDSPH {

  // view of LAMMPS' contiguous x, v, f arrays for the hot loops
  struct dbl3 {
    double x, y, z;
  };

  // the package's constants, inputs and checks are SI (kg, m, s, Pa): refuse any other units
  // style (called from each style's init, init_style or command with update->unit_style)
  inline void require_si(const char *file, int line, Error *error, const char *units,
                         const std::string &who)
  {
    if (std::string(units) != "si")
      error->all(file, line, "{} requires units si, got {}", who, units);
  }

  // index of an optional per-atom custom vector (ncols 0) or array (ncols > 0) of fix
  // property/atom, or -1 when it is missing, of another kind or size, or (need_ghost) not on ghosts
  // utils::bounds on a type string checked first: LAMMPS' parser reads "1-2" as 1 and "*1*" as
  // 1*1 without a word, and aborts on "**"; accepted: N, *, N*, *M, N*M (digits)
  inline void type_bounds(const char *file, int line, const std::string &str, int nmax, int &lo,
                          int &hi, Error *error, const std::string &who)
  {
    int stars = 0, digits = 0;
    bool other = false;
    for (char ch : str) {
      if (ch == '*')
        stars++;
      else if (ch >= '0' && ch <= '9')
        digits++;
      else
        other = true;
    }
    if (other || stars > 1 || (stars == 0 && digits == 0))
      error->all(file, line, "{}: expected a type or a type range N, *, N*, *M or N*M, got '{}'",
                 who, str);
    utils::bounds(file, line, str, 1, nmax, lo, hi, error);
  }

  inline int find_custom_optional(Atom *atom, const char *name, int want_int, int ncols,
                                  int need_ghost)
  {
    int flag, cols, ghost;
    const int idx = atom->find_custom_ghost(name, flag, cols, ghost);
    if (idx < 0 || flag != (want_int ? 0 : 1) || cols != ncols || (need_ghost && !ghost)) return -1;
    return idx;
  }

  // look up a per-atom custom vector made by fix property/atom; error naming who needs it
  inline int find_custom_or_die(Atom *atom, Error *error, const char *name, int want_int,
                                const std::string &who, int need_ghost)
  {
    int flag, cols, ghost;
    int idx = atom->find_custom_ghost(name, flag, cols, ghost);
    const char *kind = want_int ? "i" : "d";
    if (idx < 0 || flag != (want_int ? 0 : 1) || cols != 0)
      error->all(FLERR,
                 "{} requires the per-atom {} vector '{}': add e.g. "
                 "'fix state all property/atom {}_{} ghost yes'",
                 who, want_int ? "integer" : "floating-point", name, kind, name);
    if (need_ghost && !ghost)
      error->all(FLERR,
                 "{} requires per-atom '{}' on ghost atoms: use 'ghost yes' in fix property/atom",
                 who, name);
    return idx;
  }

  // over all ranks, the largest type of the local particles of phase p for which has(type) is
  // false, 0 when there is none (a style that would leave such particles without interactions)
  template <class F>
  inline int type_without(Atom *atom, MPI_Comm world, int phase_index, int p, F has)
  {
    int bad = 0;
    const int *phase = atom->ivector[phase_index];
    for (int i = 0; i < atom->nlocal; i++)
      if (phase[i] == p && !has(atom->type[i]) && atom->type[i] > bad) bad = atom->type[i];
    int any = 0;
    MPI_Allreduce(&bad, &any, 1, MPI_INT, MPI_MAX, world);
    return any;
  }

  // multi-resolution (pair_modify mix arithmetic): a type pair without pair_coeff whose I I and
  // J J have one is mixed from them in init_one (symmetric, so momentum stays exact)
  inline bool mixable(int **setflag, bool arithmetic, int i, int j)
  {
    return arithmetic && !setflag[i][j] && setflag[i][i] && setflag[j][j];
  }

  // setflag of a pair given as "pair_coeff I J mix" (the way to mix under pair hybrid/overlay,
  // which maps a sub-style to a type pair only through a pair_coeff of that sub-style)
  constexpr int MIX_REQUESTED = 2;

  // whether init_one mixes the pair (i, j) from (i, i) and (j, j)
  inline bool mixed_pair(int **setflag, bool arithmetic, int i, int j)
  {
    return setflag[i][j] == MIX_REQUESTED || mixable(setflag, arithmetic, i, j);
  }

  // "pair_coeff I J mix": marks the pairs of two different types in the ranges for mixing (the
  // diagonal keeps its own); false when the arguments are something else. I I and J J are
  // checked in init_one.
  inline bool coeff_mix(int narg, char **arg, int ilo, int ihi, int jlo, int jhi, int **setflag,
                        Error *error, const std::string &style)
  {
    if (narg < 3 || strcmp(arg[2], "mix") != 0) return false;
    if (narg > 3)
      error->all(FLERR, "Pair coeff {}: 'mix' takes no values, got '{}'", style, arg[3]);
    int count = 0;
    for (int i = ilo; i <= ihi; i++)
      for (int j = MAX(jlo, i + 1); j <= jhi; j++) {    // a type keeps its own coefficients
        setflag[i][j] = MIX_REQUESTED;
        count++;
      }
    if (count == 0)
      error->all(FLERR, "Pair coeff {} {} {} mix: no pair of two different types", style, arg[0],
                 arg[1]);
    return true;
  }

  // the arithmetic mean of a per type pair coefficient over (i, i) and (j, j): every mixing rule of
  // the CDSPH pair styles (init_one and the time-step limits)
  inline double mix_mean(double **a, int i, int j)
  {
    return 0.5 * (a[i][i] + a[j][j]);
  }

  // the error of a pair to mix whose I I or J J has no coefficients of its own
  inline void check_mix_sources(const char *file, int line, Error *error, const std::string &style,
                                int **setflag, int i, int j)
  {
    if (setflag[i][i] != 1 || setflag[j][j] != 1)
      error->all(file, line,
                 "Pair style {}: types {} {} are mixed from {} {} and {} {}: give both their "
                 "own pair_coeff",
                 style, i, j, i, i, j, j);
  }

  // the error of a type pair that is neither set nor mixable
  inline void unset_pair(const char *file, int line, Error *error, const std::string &style, int i,
                         int j)
  {
    error->all(file, line,
               "Pair style {}: pair_coeff for types {} {} is not set: give it, or give {} {} and "
               "{} {} and 'pair_modify mix arithmetic' to mix it from them (multi-resolution)",
               style, i, j, i, i, j, j);
  }

  // restart files: for every type pair i <= j, setflag and, when set, the arrays' [i][j] values;
  // a mixed pair is written as set, with the values init_one mixed
  inline void write_pair_values(FILE *fp, int n, int **setflag,
                                std::initializer_list<double **> arrays, bool arithmetic = false)
  {
    std::vector<double> buf;
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++) {
        const int set = setflag[i][j] ? setflag[i][j]
                                      : (mixable(setflag, arithmetic, i, j) ? 1 : 0);
        fwrite(&set, sizeof(int), 1, fp);
        if (!set) continue;
        buf.clear();
        for (auto a : arrays) buf.push_back(a[i][j]);
        fwrite(buf.data(), sizeof(double), buf.size(), fp);
      }
  }

  inline void read_pair_values(FILE *fp, int n, int **setflag,
                               std::initializer_list<double **> arrays, int me, MPI_Comm world,
                               Error *error)
  {
    std::vector<double> buf(arrays.size());
    for (int i = 1; i <= n; i++)
      for (int j = i; j <= n; j++) {
        if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
        if (!setflag[i][j]) continue;
        if (me == 0)
          utils::sfread(FLERR, buf.data(), sizeof(double), buf.size(), fp, nullptr, error);
        MPI_Bcast(buf.data(), (int) buf.size(), MPI_DOUBLE, 0, world);
        int k = 0;
        for (auto a : arrays) a[i][j] = buf[k++];
      }
  }

}    // namespace CDSPH
}    // namespace LAMMPS_NS

#endif
