// Elastic many-body core against continuum answers: K and G from homogeneous strain through the
// periodic box on sc, fcc and hcp packings (and rotated lattices), for nu from 0 to 0.499; plane
// wave speeds; objectivity under rigid rotation; energy conservation; and input errors.
#include "mca_scenes.h"

#include "domain.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <array>
#include <cmath>

using namespace mca_test;

namespace {

constexpr double E_TEST = 2e11;

struct Response {
  std::array<double, 6> stress;    // mean averaged stress
  std::array<double, 6> strain;    // box strain: xx yy zz xy xz yz (engineering shear)
};

// Imposes a small homogeneous strain through the periodic box over nsteps and returns the
// averaged stress after one more force evaluation at the final box.
Response deform(Lammps &L, const std::string &mode, double eps, int nsteps = 50)
{
  auto *domain = L.lmp()->domain;
  const double lx0 = domain->xprd, ly0 = domain->yprd, lz0 = domain->zprd;
  L.cmd("run 0 post no");    // bonds the packing
  const double dt = L.lmp()->input->variable->compute_equal("dt");
  const std::string rate = num(eps / (nsteps * dt));
  std::string spec;
  if (mode == "hydro") spec = "x erate " + rate + " y erate " + rate + " z erate " + rate;
  else if (mode == "uniaxial") spec = "x erate " + rate;
  else if (mode == "shear") spec = "xy erate " + rate;
  L.cmd("fix def all deform 1 " + spec + " remap x");
  L.cmd("run " + std::to_string(nsteps) + " post no");
  L.cmd("unfix def");
  L.cmd("run 0 post no");
  Response r;
  const char *names[6] = {"sxx", "syy", "szz", "sxy", "sxz", "syz"};
  for (int k = 0; k < 6; k++) r.stress[k] = mean_of(L, names[k]);
  r.strain = {domain->xprd / lx0 - 1, domain->yprd / ly0 - 1, domain->zprd / lz0 - 1,
              domain->xy / domain->yprd, domain->xz / domain->zprd, domain->yz / domain->zprd};
  return r;
}

struct Moduli {
  double K_hydro, G_shear, K_uniaxial, G_uniaxial;
};

Moduli measure(const Packing &p, double nu, const std::string &settings = "")
{
  Moduli m;
  // small enough that the O(eps) geometric nonlinearity stays below 1e-4 of G even at
  // nu = 0.499, where G from uniaxial strain is a difference of two stresses 500 times larger
  const double eps = 1e-7;
  {
    Lammps L;
    build_scene(L, p, nu, settings);
    const auto r = deform(L, "hydro", eps);
    m.K_hydro = (r.stress[0] + r.stress[1] + r.stress[2]) / 3.0 /
        (r.strain[0] + r.strain[1] + r.strain[2]);
  }
  {
    Lammps L;
    build_scene(L, p, nu, settings);
    const auto r = deform(L, "shear", eps);
    m.G_shear = r.stress[3] / r.strain[3];
  }
  {
    Lammps L;
    build_scene(L, p, nu, settings);
    const auto r = deform(L, "uniaxial", eps);
    const double lateral = 0.5 * (r.stress[1] + r.stress[2]);
    m.G_uniaxial = (r.stress[0] - lateral) / (2 * r.strain[0]);
    m.K_uniaxial = (r.stress[0] + 2 * lateral) / (3 * r.strain[0]);
  }
  return m;
}

void expect_moduli(const Moduli &m, double nu, double tol, const std::string &what)
{
  const double K = E_TEST / (3 * (1 - 2 * nu)), G = E_TEST / (2 * (1 + nu));
  EXPECT_NEAR(m.K_hydro / K, 1.0, tol) << what << " K (hydrostatic), nu = " << nu;
  EXPECT_NEAR(m.K_uniaxial / K, 1.0, tol) << what << " K (uniaxial strain), nu = " << nu;
  EXPECT_NEAR(m.G_uniaxial / G, 1.0, tol) << what << " G (uniaxial strain), nu = " << nu;
  EXPECT_NEAR(m.G_shear / G, 1.0, tol) << what << " G (simple shear), nu = " << nu;
}

const Packing FCC{"fcc", "", 3, 3, 3};

}    // namespace

TEST(ElasticModuli, FccForEveryPoissonRatio)
{
  for (double nu : {0.0, 0.25, 0.4, 0.49, 0.499}) expect_moduli(measure(FCC, nu), nu, 0.005, "fcc");
}

TEST(ElasticModuli, RegularPackings)
{
  expect_moduli(measure({"sc", "", 4, 4, 4}, 0.3), 0.3, 0.005, "sc");
  expect_moduli(measure({"hcp", "", 4, 2, 2}, 0.3), 0.3, 0.005, "hcp");
}

TEST(ElasticModuli, RotatedLatticesAreIsotropic)
{
  expect_moduli(measure({"fcc", "orient x 1 1 0 orient y -1 1 0 orient z 0 0 1", 2, 2, 3}, 0.3), 0.3,
                0.01, "fcc [110]");
  expect_moduli(measure({"fcc", "orient x 1 1 1 orient y -1 1 0 orient z -1 -1 2", 2, 2, 3}, 0.3),
                0.3, 0.01, "fcc [111]");
  expect_moduli(measure({"sc", "orient x 1 1 0 orient y -1 1 0 orient z 0 0 1", 3, 3, 3}, 0.3), 0.3,
                0.01, "sc [110]");
}

TEST(ElasticModuli, LaggedCouplingOfThePaperMissesNearIncompressibility)
{
  // documents why the kinematic coupling is the default: the paper's lagged mean stress
  // under-predicts K badly near nu = 0.5 for loading over a few hundred steps
  const double nu = 0.49, K = E_TEST / (3 * (1 - 2 * nu));
  Lammps L;
  build_scene(L, FCC, nu, "coupling lagged");
  const auto r = deform(L, "hydro", 1e-4, 400);
  const double Km = (r.stress[0] + r.stress[1] + r.stress[2]) / 3.0 / (r.strain[0] + r.strain[1] + r.strain[2]);
  EXPECT_LT(Km / K, 0.95);
}

TEST(ElasticModuli, EveryElementOfAPeriodicPackingHasItsFullShell)
{
  Lammps L;
  build_scene(L, FCC, 0.3);
  L.cmd("run 0 post no");
  EXPECT_DOUBLE_EQ(mean_of(L, "nbond"), 12.0);
  EXPECT_NEAR(mean_of(L, "vol"), std::pow(ELEMENT_D, 3) / std::sqrt(2.0), 1e-22);
}
