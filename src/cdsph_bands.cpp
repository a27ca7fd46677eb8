/* ----------------------------------------------------------------------
   CDSPH for LAMMPS: command cdsph/bands, particles of several spacings in one region

   cdsph/bands region-ID dx type fine D type around region-ID [around region-ID ...]
               [margin M] [shell W type ...]

   Fills the region with particles on square (2d) or simple cubic (3d) lattices whose rows lie
   half a spacing from each multiple of their spacing (lattice origin 0.5): spacing D and the
   given type in one window around the bounding box of each `around` region, reaching `margin`
   beyond it; one band of spacing 2 D, 4 D, ... (each below dx) around the windows for each
   `shell`, W wide; spacing dx outside. Every edge lies on a multiple of Lw, the smallest n dx
   (n = 1 ... 10) that is a multiple of every band's spacing, so that the rows of two
   neighbouring bands meet their common edge half their own spacing away: no two particles of
   neighbouring bands closer than their mean spacing, and each band's particles tile its part
   of the region exactly where the region's faces lie on multiples of the spacings there. The
   particles are made as create_atoms makes them (the same loop order, the same ownership test
   and IDs, band by band from the outside in), so a deck that used create_atoms on hand-built
   regions makes the same atoms. Static `around` regions only; windows are not wrapped across
   periodic boundaries (both refused).
------------------------------------------------------------------------- */

#include "cdsph_bands.h"

#include "atom.h"
#include "atom_vec.h"
#include "cdsph_util.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "lattice.h"
#include "modify.h"
#include "region.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr double EPSILON = 1.0e-6;    // create_atoms' insertion margin at periodic edges
static constexpr double REL = 1.0e-6;        // spacing ratios count as integers within this
static constexpr int MAX_LW = 10;            // Lw at most this many dx
static constexpr double FINITE = 1.0e15;     // a region extent beyond this is INF
static constexpr double BIG = 1.0e20;        // an unbounded box edge

namespace {
bool is_multiple(double L, double s)
{
  return std::fabs(L / s - std::round(L / s)) < REL;
}
}    // namespace

/* ---------------------------------------------------------------------- */

void CDSPHBands::command(int narg, char **arg)
{
  if (domain->box_exist == 0)
    error->all(FLERR, "cdsph/bands: the simulation box is not defined yet: give create_box first");
  if (modify->nfix_restart_peratom)
    error->all(FLERR,
               "cdsph/bands: cannot add particles after reading a restart file with "
               "per-atom state");
  if (domain->triclinic)
    error->all(FLERR, "cdsph/bands: needs an orthogonal box (the bands are axis-aligned boxes)");
  CDSPH::require_si(FLERR, error, update->unit_style, "cdsph/bands");
  dim = domain->dimension;

  double dx = 0.0, fine = 0.0, margin = 0.0;
  int type = 0, ftype = 0;
  std::vector<Region *> around;
  std::vector<std::pair<double, int>> shells;
  parse(narg, arg, dx, type, fine, ftype, margin, around, shells);

  // the spacings between D and dx: 2 D, 4 D, ... below dx (each ratio at most 2)
  std::vector<double> mid;
  for (double s = 2.0 * fine; s < dx * (1.0 - REL); s *= 2.0) mid.push_back(s);
  if (shells.size() != mid.size()) {
    std::string want;
    for (double s : mid) want += fmt::format(" {:g}", s);
    error->all(FLERR,
               "cdsph/bands: fine spacing {} with dx {} needs {} shell keyword(s), one per band of "
               "spacing{} (each spacing ratio at most 2), got {}",
               fine, dx, mid.size(), mid.empty() ? " (none)" : want, shells.size());
  }

  // Lw: the smallest n dx that is a multiple of every band's spacing
  double Lw = 0.0;
  for (int n = 1; n <= MAX_LW && Lw == 0.0; n++) {
    const double L = n * dx;
    bool ok = is_multiple(L, fine);
    for (double s : mid) ok = ok && is_multiple(L, s);
    if (ok) Lw = L;
  }
  if (Lw == 0.0)
    error->all(FLERR,
               "cdsph/bands: no multiple of dx {} up to {} dx is also one of the bands' spacings "
               "(fine {}{}), so the bands' lattices cannot meet at their edges; expected D/dx a "
               "simple ratio (e.g. D 0.5, 0.35, 0.25 or 0.2 with dx 1)",
               dx, MAX_LW, fine, mid.empty() ? "" : fmt::format(", shells from {:g}", mid[0]));

  // the windows: each region's bounding box grown by margin, its edges rounded out to Lw
  std::vector<std::vector<Box>> grown(1 + mid.size());
  for (auto *r : around) {
    const double lo[3] = {r->extent_xlo, r->extent_ylo, r->extent_zlo};
    const double hi[3] = {r->extent_xhi, r->extent_yhi, r->extent_zhi};
    Box b{};
    for (int d = 0; d < 3; d++) {
      if (d == 2 && dim == 2) {
        b.lo[d] = -BIG;
        b.hi[d] = BIG;
        continue;
      }
      b.lo[d] = std::floor((lo[d] - margin) / Lw) * Lw;
      b.hi[d] = std::ceil((hi[d] + margin) / Lw) * Lw;
    }
    grown[0].push_back(b);
  }
  // each shell: the previous boxes grown by its width, rounded up to Lw
  for (size_t k = 0; k < mid.size(); k++) {
    const double w = std::ceil(shells[k].first / Lw) * Lw;
    for (const Box &p : grown[k]) {
      Box b = p;
      for (int d = 0; d < dim; d++) {
        b.lo[d] = p.lo[d] - w;
        b.hi[d] = p.hi[d] + w;
      }
      grown[k + 1].push_back(b);
    }
  }

  // a window or shell across a periodic boundary is not wrapped to the other side: refused
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  static const char *const axis[3] = {"x", "y", "z"};
  for (const Box &b : grown.back())
    for (int d = 0; d < dim; d++) {
      const double blo = domain->boxlo[d], bhi = domain->boxhi[d];
      if (periodic[d] && (b.lo[d] < blo || b.hi[d] > bhi))
        error->all(FLERR,
                   "cdsph/bands: a {} [{:g}, {:g}] along {} crosses the periodic boundary of the "
                   "box [{:g}, {:g}]; expected the windows{} inside the box along a periodic "
                   "direction (they are not wrapped)",
                   mid.empty() ? "window" : "window with its shells", b.lo[d], b.hi[d], axis[d],
                   blo, bhi, mid.empty() ? "" : " and shells");
    }

  // the bands from the outside in, as a deck with create_atoms would make them
  static const std::vector<Box> none;
  std::vector<Band> bands;
  bands.push_back({dx, type, "outside", &grown.back(), &none});
  for (int k = (int) mid.size() - 1; k >= 0; k--)
    bands.push_back(
        {mid[k], shells[k].second, fmt::format("shell {}", k + 1), &grown[k], &grown[k + 1]});
  bands.push_back({fine, ftype, "windows", &none, &grown[0]});

  set_subdomain();
  if (comm->me == 0) {
    std::string msg = fmt::format("cdsph/bands: band edges on multiples of {:g} m; windows", Lw);
    for (const Box &b : grown[0]) {
      msg += fmt::format(" [{:g}, {:g}] x [{:g}, {:g}]", b.lo[0], b.hi[0], b.lo[1], b.hi[1]);
      if (dim == 3) msg += fmt::format(" x [{:g}, {:g}]", b.lo[2], b.hi[2]);
    }
    utils::logmesg(lmp, msg + "\n");
  }
  for (const Band &b : bands) {
    const bigint n = add_band(b);
    if (comm->me == 0)
      utils::logmesg(lmp, "cdsph/bands: {} particles of type {} at spacing {:g} ({})\n", n, b.type,
                     b.spacing, b.name);
  }
}

/* ---------------------------------------------------------------------- */

void CDSPHBands::parse(int narg, char **arg, double &dx, int &type, double &fine, int &ftype,
                       double &margin, std::vector<Region *> &around,
                       std::vector<std::pair<double, int>> &shells)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "cdsph/bands", error);
  auto region = [&](const char *id, const char *what) {
    Region *r = domain->get_region_by_id(id);
    if (!r) error->all(FLERR, "cdsph/bands {}: region {} does not exist", what, id);
    r->init();
    r->prematch();
    return r;
  };
  auto atype = [&](const char *s, const char *what) {
    const int t = utils::expand_type_int(FLERR, s, Atom::ATOM, lmp);
    if (t < 1 || t > atom->ntypes)
      error->all(FLERR, "cdsph/bands {}: atom type {} is not in 1 ... {}", what, s, atom->ntypes);
    return t;
  };
  auto spacing = [&](const char *s, const char *what) {
    const double v = utils::numeric(FLERR, s, false, lmp);
    if (!(v > 0.0)) error->all(FLERR, "cdsph/bands {}: expected a spacing > 0, got {}", what, s);
    return v;
  };
  fill = region(arg[0], "fill");
  dx = spacing(arg[1], "dx");
  type = atype(arg[2], "type");
  int iarg = 3;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "fine") {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "cdsph/bands fine", error);
      fine = spacing(arg[iarg + 1], "fine");
      ftype = atype(arg[iarg + 2], "fine");
      iarg += 3;
    } else if (kw == "around") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "cdsph/bands around", error);
      Region *r = region(arg[iarg + 1], "around");
      if (r->dynamic_check())
        error->all(FLERR,
                   "cdsph/bands around {}: the region moves or has variable parameters; expected "
                   "a static region (its bounding box is taken once, where it was defined)",
                   arg[iarg + 1]);
      const double lo[3] = {r->extent_xlo, r->extent_ylo, r->extent_zlo};
      const double hi[3] = {r->extent_xhi, r->extent_yhi, r->extent_zhi};
      bool finite = r->bboxflag;
      for (int d = 0; d < dim; d++) finite = finite && lo[d] > -FINITE && hi[d] < FINITE;
      if (!finite)
        error->all(FLERR,
                   "cdsph/bands around {}: the region has no finite bounding box in {} "
                   "dimensions (expected a bounded region, side in: block, sphere, cylinder "
                   "with finite ends in 3d, cone, prism, or a union or intersection of them)",
                   arg[iarg + 1], dim);
      around.push_back(r);
      iarg += 2;
    } else if (kw == "margin") {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "cdsph/bands margin", error);
      margin = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(margin >= 0.0))
        error->all(FLERR, "cdsph/bands margin: expected a length >= 0, got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "shell") {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "cdsph/bands shell", error);
      const double w = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(w > 0.0))
        error->all(FLERR, "cdsph/bands shell: expected a width W > 0, got {}", arg[iarg + 1]);
      shells.emplace_back(w, atype(arg[iarg + 2], "shell"));
      iarg += 3;
    } else
      error->all(FLERR, "cdsph/bands: unknown keyword '{}', expected fine, around, margin or shell",
                 kw);
  }
  if (fine == 0.0)
    error->all(FLERR, "cdsph/bands: 'fine D type' is required (the windows' spacing and type)");
  if (around.empty())
    error->all(FLERR,
               "cdsph/bands: at least one 'around region-ID' is required (an opening "
               "that a window surrounds)");
  if (!(fine < dx * (1.0 - REL)))
    error->all(FLERR, "cdsph/bands fine: expected a spacing below dx {}, got {}", dx, fine);
}

/* ----------------------------------------------------------------------
   my subdomain as create_atoms takes it: at a periodic edge the lowest proc reaches EPSILON
   below it and the highest stops 2 EPSILON short, so that no site is made twice
------------------------------------------------------------------------- */

void CDSPHBands::set_subdomain()
{
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  for (int d = 0; d < 3; d++) {
    sublo[d] = domain->sublo[d];
    subhi[d] = domain->subhi[d];
    if (!periodic[d]) continue;
    const double eps = domain->prd[d] * EPSILON;
    if (comm->layout != Comm::LAYOUT_TILED) {
      if (comm->myloc[d] == 0) sublo[d] -= eps;
      if (comm->myloc[d] == comm->procgrid[d] - 1) subhi[d] -= 2.0 * eps;
    } else {
      if (comm->mysplit[d][0] == 0.0) sublo[d] -= eps;
      if (comm->mysplit[d][1] == 1.0) subhi[d] -= 2.0 * eps;
    }
  }
}

/* ---------------------------------------------------------------------- */

bool CDSPHBands::inside(const std::vector<Box> &boxes, const double *x) const
{
  for (const Box &b : boxes) {
    bool in = true;
    for (int d = 0; d < dim; d++) in = in && x[d] >= b.lo[d] && x[d] <= b.hi[d];
    if (in) return true;
  }
  return false;
}

/* ----------------------------------------------------------------------
   one band's particles, made and numbered as create_atoms makes them; returns their count
------------------------------------------------------------------------- */

bigint CDSPHBands::add_band(const Band &band)
{
  const std::string s = fmt::format("{:.17g}", band.spacing);
  std::vector<std::string> words = {dim == 2 ? "sq" : "sc",  s, "origin", "0.5", "0.5",
                                    dim == 2 ? "0.0" : "0.5"};
  std::vector<char *> args;
  for (auto &w : words) args.push_back(&w[0]);
  Lattice lat(lmp, (int) args.size(), args.data());

  // loop bounds: my subdomain, narrowed to the band's outer boxes (or the fill region's bbox)
  double lo[3] = {sublo[0], sublo[1], sublo[2]}, hi[3] = {subhi[0], subhi[1], subhi[2]};
  double blo[3] = {BIG, BIG, BIG}, bhi[3] = {-BIG, -BIG, -BIG};
  if (!band.outer->empty()) {
    for (const Box &b : *band.outer)
      for (int d = 0; d < dim; d++) {
        blo[d] = std::min(blo[d], b.lo[d]);
        bhi[d] = std::max(bhi[d], b.hi[d]);
      }
  } else if (fill->bboxflag && !fill->dynamic_check()) {
    const double rlo[3] = {fill->extent_xlo, fill->extent_ylo, fill->extent_zlo};
    const double rhi[3] = {fill->extent_xhi, fill->extent_yhi, fill->extent_zhi};
    for (int d = 0; d < dim; d++) blo[d] = rlo[d], bhi[d] = rhi[d];
  }
  for (int d = 0; d < dim; d++)
    if (blo[d] <= bhi[d]) lo[d] = std::max(lo[d], blo[d]), hi[d] = std::min(hi[d], bhi[d]);
  // (an empty range on this proc still takes part in the collective steps below)
  int ilo[3] = {0, 0, 0}, ihi[3] = {-1, -1, -1};
  bool empty = false;
  int toolarge = 0, toolarge_all = 0;
  for (int d = 0; d < dim; d++) empty = empty || hi[d] < lo[d];
  for (int d = 0; d < dim && !empty; d++) {
    const double a = std::floor(lo[d] / band.spacing) - 2.0;
    const double b = std::ceil(hi[d] / band.spacing) + 2.0;
    if (a <= -MAXSMALLINT || b >= MAXSMALLINT) {
      toolarge = 1;
      empty = true;
      break;
    }
    ilo[d] = static_cast<int>(a);
    ihi[d] = static_cast<int>(b);
  }
  MPI_Allreduce(&toolarge, &toolarge_all, 1, MPI_INT, MPI_MAX, world);
  if (toolarge_all)
    error->all(FLERR,
               "cdsph/bands: the {} band's lattice of spacing {:g} has 2^31 or more sites along "
               "one axis of a proc's subdomain; expected a larger spacing or more procs",
               band.name, band.spacing);
  if (dim == 2 && !empty) ilo[2] = ihi[2] = 0;
  if (empty) ilo[0] = ilo[1] = ilo[2] = 0, ihi[0] = ihi[1] = ihi[2] = -1;

  if (atom->map_style != Atom::MAP_NONE) atom->map_clear();
  atom->nghost = 0;
  atom->avec->clear_bonus();
  const bigint natoms_previous = atom->natoms;
  const int nlocal_previous = atom->nlocal;

  for (int k = ilo[2]; k <= ihi[2]; k++)
    for (int j = ilo[1]; j <= ihi[1]; j++)
      for (int i = ilo[0]; i <= ihi[0]; i++)
        for (int m = 0; m < lat.nbasis; m++) {
          double x[3] = {i + lat.basis[m][0], j + lat.basis[m][1], k + lat.basis[m][2]};
          lat.lattice2box(x[0], x[1], x[2]);
          if (!fill->match(x[0], x[1], x[2])) continue;
          if (!band.outer->empty() && !inside(*band.outer, x)) continue;
          if (inside(*band.inner, x)) continue;
          if (x[0] < sublo[0] || x[0] >= subhi[0] || x[1] < sublo[1] || x[1] >= subhi[1] ||
              x[2] < sublo[2] || x[2] >= subhi[2])
            continue;
          atom->avec->create_atom(band.type, x);
        }

  // as create_atoms: per-atom state of fixes, the count, IDs, the map
  atom->data_fix_compute_variable(nlocal_previous, atom->nlocal);
  bigint nblocal = atom->nlocal;
  MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (atom->natoms < 0 || atom->natoms >= MAXBIGINT)
    error->all(FLERR, "cdsph/bands: too many atoms");
  if (atom->tag_enable) atom->tag_extend();
  atom->tag_check();
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
  return atom->natoms - natoms_previous;
}
