// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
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
#include <cstdio>
#include <string>
#include <vector>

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
  if (mode == "hydro")
    spec = "x erate " + rate + " y erate " + rate + " z erate " + rate;
  else if (mode == "biaxial")
    spec = "x erate " + rate + " y erate " + rate;
  else if (mode == "uniaxial")
    spec = "x erate " + rate;
  else if (mode == "shear")
    spec = "xy erate " + rate;
  if (mode == "shear_v") {
    // the affine motion carried by the velocities; the box tilt moves only the images
    spec = "xy erate " + rate;
    L.cmd("velocity all ramp vx 0.0 " + num(eps / (nsteps * dt) * domain->yprd) + " y " +
          num(domain->boxlo[1]) + " " + num(domain->boxhi[1]) + " units box");
    L.cmd("fix def all deform 1 " + spec + " remap v");
  } else {
    L.cmd("fix def all deform 1 " + spec + " remap x");
  }
  L.cmd("run " + std::to_string(nsteps) + " post no");
  L.cmd("unfix def");
  if (mode == "shear_v") L.cmd("velocity all set 0.0 0.0 0.0");
  L.cmd("run 0 post no");
  Response r;
  const char *names[6] = {"sxx", "syy", "szz", "sxy", "sxz", "syz"};
  for (int k = 0; k < 6; k++) r.stress[k] = mean_of(L, names[k]);
  r.strain = {domain->xprd / lx0 - 1,    domain->yprd / ly0 - 1,    domain->zprd / lz0 - 1,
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
    m.K_hydro =
        (r.stress[0] + r.stress[1] + r.stress[2]) / 3.0 / (r.strain[0] + r.strain[1] + r.strain[2]);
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
  if (rank() == 0)
    std::printf("moduli %-10s nu=%-5g K/K0: hydrostatic %.5f uniaxial %.5f  G/G0: shear %.5f "
                "uniaxial %.5f\n",
                what.c_str(), nu, m.K_hydro / K, m.K_uniaxial / K, m.G_shear / G, m.G_uniaxial / G);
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

TEST(ElasticModuli, SimpleShearCarriedByVelocitiesAcrossPeriodicImages)
{
  // fix deform remap v: interior pairs see the shear through the atoms' motion, pairs across
  // the periodic boundary through the tilting images; both must add up to G gamma
  const double nu = 0.3, G = E_TEST / (2 * (1 + nu));
  Lammps L;
  build_scene(L, FCC, nu);
  const auto r = deform(L, "shear_v", 1e-7);
  if (rank() == 0) std::printf("moduli shear remap v: G/G0 %.5f\n", r.stress[3] / r.strain[3] / G);
  EXPECT_NEAR(r.stress[3] / r.strain[3] / G, 1.0, 0.005);
}

TEST(ElasticModuli, AuxeticMaterials)
{
  // negative Poisson ratios: the kinematic coupling has no convergence limit (the paper's lagged
  // one diverges below nu = -1/4)
  for (double nu : {-0.2, -0.5}) expect_moduli(measure(FCC, nu), nu, 0.005, "fcc");
}

TEST(ElasticModuli, RegularPackings)
{
  expect_moduli(measure({"sc", "", 4, 4, 4}, 0.3), 0.3, 0.005, "sc");
  expect_moduli(measure({"hcp", "", 4, 2, 2}, 0.3), 0.3, 0.005, "hcp");
}

TEST(ElasticModuli, RotatedLatticesAreIsotropic)
{
  expect_moduli(measure({"fcc", "orient x 1 1 0 orient y -1 1 0 orient z 0 0 1", 2, 2, 3}, 0.3),
                0.3, 0.01, "fcc [110]");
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
  const double Km =
      (r.stress[0] + r.stress[1] + r.stress[2]) / 3.0 / (r.strain[0] + r.strain[1] + r.strain[2]);
  EXPECT_LT(Km / K, 0.95);
}

TEST(ElasticModuli, EveryElementOfAPeriodicPackingHasItsFullShell)
{
  Lammps L;
  build_scene(L, FCC, 0.3);
  L.cmd("run 0 post no");
  EXPECT_DOUBLE_EQ(mean_of(L, "nbond"), 12.0);
  EXPECT_NEAR(mean_of(L, "vol"), std::pow(ELEMENT_D, 3) / std::sqrt(2.0), 1e-22);
  EXPECT_LT(L.lmp()->input->variable->compute_equal("c_resid"), 1e-12);    // identity of (4)
}

TEST(ElasticObjectivity, RigidTranslationAddsNoStress)
{
  Lammps L;
  build_scene(L, {"fcc", "", 3, 3, 3}, 0.3);
  L.cmds({"run 0 post no", "velocity all set 5.0 -3.0 2.0", "run 500 post no"});
  for (const char *q : {"sxx", "syy", "szz", "sxy", "sxz", "syz"})
    EXPECT_LT(std::fabs(mean_of(L, q)), 1e-3) << q;
}

TEST(ElasticGeometry, IrregularPackingKeepsTheTraceOfTheIdentity)
{
  // fcc with random displacements of 2% of d: Laguerre cells of the bonded partners keep the
  // trace of (1/V) sum q S n n = I exactly; its deviatoric residual is reported per element
  Lammps L;
  build_scene(L, FCC, 0.3, "tolerance 0.1", 0.1);
  L.cmds({"neighbor 2e-4 bin", "displace_atoms all random 2e-5 2e-5 2e-5 4711 units box",
          "compute tr all mca/atom resid", "compute trmax all reduce max c_tr", "run 0 post no"});
  const double resid = L.lmp()->input->variable->compute_equal("c_trmax");
  if (rank() == 0) std::printf("irregular fcc (2%% of d): max residual %.4f\n", resid);
  EXPECT_GT(resid, 1e-6);
  EXPECT_LT(resid, 0.2);
}

namespace {

// Quarter period of a standing plane wave in a long periodic box, from the first zero of the
// projected velocity; returns the measured speed over the theoretical one.
double measure_wave_speed_ratio(double nu, bool pressure);

double wave_speed_ratio(double nu, bool pressure)
{
  const double ratio = measure_wave_speed_ratio(nu, pressure);
  if (rank() == 0)
    std::printf("wave %s nu=%g speed/theory %.5f\n", pressure ? "P" : "S", nu, ratio);
  return ratio;
}

double measure_wave_speed_ratio(double nu, bool pressure)
{
  const double E = E_TEST, rho = 7800, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
  const double c = pressure ? std::sqrt((K + 4 * G / 3) / rho) : std::sqrt(G / rho);
  Lammps L;
  build_scene(L, {"fcc", "", 24, 2, 2}, nu, "", 0.05);
  L.cmd("run 0 post no");
  const std::string comp = pressure ? "vx" : "vy";
  L.cmds({"variable k equal 2*PI/lx", "variable amp atom 0.01*sin(v_k*x)",
          "velocity all set " + std::string(pressure ? "v_amp 0 0" : "0 v_amp 0"),
          "variable proj atom " + comp + "*sin(v_k*x)", "compute proj all reduce sum v_proj",
          "thermo_style custom step c_proj", "thermo 1", "run 0 post no"});
  auto *var = L.lmp()->input->variable;
  const double dt = var->compute_equal("dt"), lx = var->compute_equal("lx");
  double prev = var->compute_equal("c_proj"), t = 0;
  for (int step = 0; step < 5000; step++) {
    L.cmd("run 1 pre no post no");
    t += dt;
    const double p = var->compute_equal("c_proj");
    if (prev > 0 && p <= 0) {
      const double tq = t - dt + dt * prev / (prev - p);
      return lx / (4 * tq) / c;
    }
    prev = p;
  }
  ADD_FAILURE() << "no quarter period found";
  return 0;
}

}    // namespace

TEST(ElasticWaves, PlaneWaveSpeedsMatchTheContinuum)
{
  for (double nu : {0.3, 0.49}) {
    EXPECT_NEAR(wave_speed_ratio(nu, true), 1.0, 0.01) << "P wave, nu = " << nu;
    EXPECT_NEAR(wave_speed_ratio(nu, false), 1.0, 0.01) << "S wave, nu = " << nu;
  }
}

TEST(ElasticObjectivity, PrestressedBodyTurnedBy90DegreesCarriesTheTurnedStress)
{
  // a free fcc block, sheared by prescribed motion (fix move), then turned rigidly by 90 degrees
  // about z (fix move rotate also turns the elements); its mean stress must turn with it
  Lammps L;
  const auto file = material_file(E_TEST, 0.3);
  L.cmds({"units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary f f f",
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          "region box block -2 6 -2 6 -2 6",
          "region body block 0 4 0 4 0 4",
          "create_box 1 box",
          "create_atoms 1 region body",
          "set type 1 diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "pair_style mca",
          "pair_coeff * * " + file + " m",
          "timestep 1e-8",
          "compute mca all mca/atom sxx syy szz sxy sxz syz",
          "compute mean all reduce ave c_mca[1] c_mca[2] c_mca[3] c_mca[4] c_mca[5] c_mca[6]",
          "thermo_style custom step c_mean[1] c_mean[2] c_mean[4]",
          "thermo 100",
          "run 0 post no",
          "variable ramp equal ramp(0,1)",
          "variable dx atom 2e-4*v_ramp*(y-0.0028)",
          "variable dy atom 1e-4*v_ramp*(x-0.0028)",
          "fix pre all move variable v_dx v_dy NULL NULL NULL NULL units box",
          "run 200 post no",
          "unfix pre",
          "run 0 post no"});
  auto *var = L.lmp()->input->variable;
  double before[6], after[6];
  for (int k = 0; k < 6; k++)
    before[k] = var->compute_equal("c_mean[" + std::to_string(k + 1) + "]");
  const int nsteps = 4000;    // 0.0225 degrees per step; the error falls with the step
  L.cmds({"fix turn all move rotate 0.0028284271247461901 0.0028284271247461901 "
          "0.0028284271247461901 0 0 1 " +
              num(4 * nsteps * 1e-8) + " units box",
          "run " + std::to_string(nsteps) + " post no", "unfix turn", "run 0 post no"});
  for (int k = 0; k < 6; k++)
    after[k] = var->compute_equal("c_mean[" + std::to_string(k + 1) + "]");
  const double scale = std::fabs(before[3]);
  ASSERT_GT(scale, 1e6);    // the body carries a real shear pre-stress
  // R = rotation by +90 about z: s'xx = syy, s'yy = sxx, s'xy = -sxy, s'xz = -syz, s'yz = sxz
  const double expected[6] = {before[1], before[0], before[2], -before[3], -before[5], before[4]};
  for (int k = 0; k < 6; k++) EXPECT_NEAR(after[k], expected[k], 1e-3 * scale) << "component " << k;
}

namespace {

// Runs a freely vibrating scene (set up, its total energy v_etot defined) for blocks x 100 steps:
// velocity Verlet conserves a shadow energy, so the total fluctuates by O(dt^2) without drift.
void expect_energy_conserved(Lammps &L, int blocks)
{
  auto *var = L.lmp()->input->variable;
  const double e0 = var->compute_equal("v_etot");
  ASSERT_GT(e0, 0.0);
  std::vector<double> e;
  for (int block = 0; block < blocks; block++) {
    L.cmd("run 100 pre no post no");
    e.push_back(var->compute_equal("v_etot"));
  }
  const size_t ends = e.size() / 5;    // the means over the first and the last fifth
  double worst = 0, first = 0, last = 0;
  for (size_t k = 0; k < e.size(); k++) {
    worst = std::max(worst, std::fabs(e[k] - e0) / e0);
    if (k < ends) first += e[k] / ends;
    if (k >= e.size() - ends) last += e[k] / ends;
  }
  EXPECT_LT(worst, 0.01) << "largest relative energy error over " << 100 * blocks << " steps";
  EXPECT_LT(std::fabs(last - first) / e0, 1e-3) << "energy drift over " << 100 * blocks << " steps";
}

const std::vector<std::string> TOTAL_ENERGY = {
    "compute erot all erotate/sphere", "variable etot equal pe+ke+c_erot",
    "thermo_style custom step pe ke c_erot v_etot", "thermo 100", "run 0 post no"};

}    // namespace

TEST(ElasticEnergy, FreeVibrationConservesEnergy)
{
  // 10^4 steps at dt = 0.1 d/c_p
  Lammps L;
  build_scene(L, FCC, 0.3, "", 0.1);
  L.cmds({"run 0 post no", "displace_atoms all random 1e-7 1e-7 1e-7 4711 units box"});
  L.cmds(TOTAL_ENERGY);
  expect_energy_conserved(L, 100);
}

// A free block (its faces, edges and corners with the offset surface bonds) vibrating freely:
// the offsets' torques match their kinematics, so the energy is conserved as in the bulk.
TEST(ElasticEnergy, FreeBlockWithSurfaceBondsConservesEnergy)
{
  Lammps L;
  L.cmds({"units si", "atom_style mca", "atom_modify map array", "boundary f f f",
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D), "region box block -2 6 -2 6 -2 6",
          "region body block 0 4 0 4 0 4", "create_box 1 box", "create_atoms 1 region body",
          "set type 1 diameter " + num(ELEMENT_D), "comm_modify vel yes", "neighbor 1e-5 bin",
          "pair_style mca", "pair_coeff * * " + material_file(E_TEST, 0.3) + " m",
          "fix nve all nve/sphere", "timestep 2e-8", "run 0 post no",
          "displace_atoms all random 1e-7 1e-7 1e-7 4711 units box",
          "set group all omega 2000 -1000 500"});
  L.cmds(TOTAL_ENERGY);
  expect_energy_conserved(L, 50);
}

// The cantilever of validation/in.cantilever, 5 atomic planes thick (m = 2, 513 elements): its tip
// compliance w E a / P against the CalculiX reference of the same body, loaded where MCA's load
// acts, 705.493353 (Richardson, doc/validation_fem.md): within 1.5% (1.0% measured; the target
// of a beam this thin is 3%; 4.5% with the edges' offsets those of the faces, 13.8% with the
// surface bonds on their axes).
TEST(ElasticSurfaces, FivePlaneCantileverBendsAsItsFiniteElementBody)
{
  Lammps L;
  L.cmds({"variable vdir index " MCA_SOURCE_DIR "/validation", "variable method index mca",
          "variable m index 2", "include " MCA_SOURCE_DIR "/validation/in.cantilever"});
  auto *var = L.lmp()->input->variable;
  const double a = std::sqrt(2.0) * var->compute_equal("v_d");
  const double compliance =
      var->compute_equal("c_wtip") * var->compute_equal("v_E") * a / var->compute_equal("v_P");
  if (rank() == 0) std::printf("cantilever m = 2: w E a / P = %.6f\n", compliance);
  EXPECT_NEAR(compliance / 705.493353, 1.0, 0.015);
}

TEST(PairMCAInput, BadInputIsAClearError)
{
  auto scene = [](Lammps &L) {
    L.cmds({"units si", "atom_style mca", "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
            "region box block 0 2 0 2 0 2", "create_box 2 box", "create_atoms 1 box",
            "set type 1 diameter " + num(ELEMENT_D), "comm_modify vel yes", "neighbor 1e-5 bin"});
  };
  const std::string lib = std::string(MCA_SOURCE_DIR) + "/potentials/test_materials.mca";
  {
    Lammps L;
    scene(L);
    EXPECT_LAMMPS_ERROR(L, "pair_style mca bogus 1", "Unknown pair_style mca keyword: bogus");
    EXPECT_LAMMPS_ERROR(L, "pair_style mca tolerance -1", "tolerance -1: must be in");
    EXPECT_LAMMPS_ERROR(L, "pair_style mca coupling maybe",
                        "coupling maybe: use kinematic or lagged");
    EXPECT_LAMMPS_ERROR(L, "pair_style mca surface_trace scaled",
                        "surface_trace scaled: use free or measured");
    EXPECT_LAMMPS_ERROR(L, "pair_style mca surface_balance maybe",
                        "Expected boolean parameter instead of 'maybe'");
    L.cmd("pair_style mca");
    EXPECT_LAMMPS_ERROR(L, "pair_coeff * * " + lib + " steel_like unobtainium",
                        "Material unobtainium for atom type 2 is not in material file");
    EXPECT_LAMMPS_ERROR(L, "pair_coeff * * " + lib + " steel_like", "expected \\* \\* FILE and 2");
    EXPECT_LAMMPS_ERROR(L, "pair_coeff * * /nonexistent.mca steel_like soft",
                        "Cannot open pair_style mca material file");
  }
  const auto write = [](const std::string &name, const std::string &text) {
    return write_file(temp_path(name), text);
  };
  {
    Lammps L;
    scene(L);
    L.cmd("pair_style mca");
    EXPECT_LAMMPS_ERROR(
        L,
        "pair_coeff * * " +
            write("nu.mca", "# UNITS: si\nmaterial a\n density 1\n E 1e9\n nu 0.5\n") + " a a",
        "nu must be in \\(-1, 0.5\\)");
    EXPECT_LAMMPS_ERROR(
        L,
        "pair_coeff * * " +
            write("neg.mca", "# UNITS: si\nmaterial a\n density 1\n K -1e9\n G 1e9\n") + " a a",
        "K and G must be > 0");
    EXPECT_LAMMPS_ERROR(L,
                        "pair_coeff * * " +
                            write("missing.mca", "# UNITS: si\nmaterial a\n density 1\n E 1e9\n") +
                            " a a",
                        "give the elastic constants");
    EXPECT_LAMMPS_ERROR(L,
                        "pair_coeff * * " +
                            write("nounits.mca", "material a\n density 1\n E 1e9\n nu 0.3\n") +
                            " a a",
                        "has no 'UNITS:' tag");
    EXPECT_LAMMPS_ERROR(
        L,
        "pair_coeff * * " +
            write("metal.mca", "# UNITS: metal\nmaterial a\n density 1\n E 1e9\n nu 0.3\n") +
            " a a",
        "requires metal units|not in the units of this run");
  }
  {
    Lammps L;    // time step above the stable limit
    scene(L);
    L.cmds({"pair_style mca", "pair_coeff * * " + lib + " steel_like soft", "timestep 1e-6"});
    EXPECT_LAMMPS_ERROR(L, "run 0", "Time step 1e-06 exceeds the critical time step");
  }
  {
    Lammps L;    // ghosts without velocities
    L.cmds({"units si", "atom_style mca", "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
            "region box block 0 2 0 2 0 2", "create_box 1 box", "create_atoms 1 box",
            "neighbor 1e-5 bin", "pair_style mca", "pair_coeff * * " + lib + " steel_like",
            "timestep 1e-9"});
    EXPECT_LAMMPS_ERROR(L, "run 0", "requires ghost atoms store velocity: use comm_modify vel yes");
  }
  {
    Lammps L;    // wrong atom style
    L.cmds({"units si", "atom_style sphere", "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
            "region box block 0 2 0 2 0 2", "create_box 1 box", "create_atoms 1 box",
            "comm_modify vel yes", "neighbor 1e-5 bin", "pair_style mca",
            "pair_coeff * * " + lib + " steel_like", "timestep 1e-9"});
    EXPECT_LAMMPS_ERROR(L, "run 0", "Pair style mca requires atom style mca");
  }
  {
    Lammps L;    // a duplicated element
    scene(L);
    L.cmds({"create_atoms 1 single 0 0 0 units box", "set type 1 diameter " + num(ELEMENT_D),
            "pair_style mca", "pair_coeff * * " + lib + " steel_like soft", "timestep 1e-9"});
    EXPECT_LAMMPS_ERROR(L, "run 0", "elements (1 and 33|33 and 1) are at the same position");
  }
  {
    Lammps L;    // a skin too small to see the pairs that should bond
    scene(L);
    L.cmds({"neighbor 1e-7 bin", "pair_style mca", "pair_coeff * * " + lib + " steel_like soft",
            "timestep 1e-9"});
    EXPECT_LAMMPS_ERROR(L, "run 0", "exceeds the neighbor skin");
  }
}

namespace {

// Relaxation and the sums a stretched bar or strip is measured by: c_force (sum of sxx V),
// c_cells (sum of V) and c_scales (the smallest trace scale)
const std::vector<std::string> STRETCH_OUTPUT = {"timestep 2e-8",
                                                 "fix 2 all damping/cundall 0.7 0.7",
                                                 "compute s all mca/atom sxx vol tscale",
                                                 "variable sv atom c_s[1]*c_s[2]",
                                                 "compute force all reduce sum v_sv",
                                                 "compute cells all reduce sum c_s[2]",
                                                 "compute scales all reduce min c_s[3]"};

// stretches the box along x by 5e-6 (fix deform), relaxes, and returns the strain
double stretch_along_x(Lammps &L)
{
  auto *var = L.lmp()->input->variable;
  const double lx0 = var->compute_equal("lx");
  L.cmds({"fix 3 all deform 1 x erate 0.05 remap x", "run 5000 post no", "unfix 3",
          "run 5000 post no"});
  return var->compute_equal("lx") / lx0 - 1;
}

// E of a bar periodic along x, free in y and z, m x m fcc cells in section (2m + 1 atomic
// planes), stretched along x (bench/in.bar is the same scene as an input script); checks at its
// start that the cells fill the section and the trace scales of its cells
double bar_youngs_modulus(int m, const std::string &pair_style)
{
  const auto file = material_file(E_TEST, 0.3);
  const double a = std::sqrt(2.0) * ELEMENT_D;
  Lammps L;
  L.cmds({"units si", "atom_style mca", "atom_modify map array", "boundary p f f",
          "comm_modify vel yes", "lattice fcc " + num(a),
          "region box block 0 4 -2 " + std::to_string(m + 2) + " -2 " + std::to_string(m + 2),
          "create_box 1 box",
          "region bar block 0 4 0 " + std::to_string(m) + " 0 " + std::to_string(m),
          "create_atoms 1 region bar", "set type 1 diameter " + num(ELEMENT_D), "neighbor 1e-5 bin",
          pair_style, "pair_coeff * * " + file + " m", "fix 1 all nve/sphere"});
  L.cmds(STRETCH_OUTPUT);
  L.cmds({"compute interior all reduce max c_s[3]",
          "thermo_style custom step c_force c_cells c_scales c_interior", "thermo 1000",
          "run 0 post no"});
  auto *var = L.lmp()->input->variable;
  const double lx0 = var->compute_equal("lx");
  const double area = (m + 0.5) * a * (m + 0.5) * a;    // 2m + 1 atomic planes of a/2
  EXPECT_NEAR(var->compute_equal("c_cells") / (lx0 * area), 1.0, 1e-12) << m;
  // the trace scales: 1 inside, (1 - 2 nu)/(1 - 1.25 nu) at the edges (fabric 1/2, 3/4, 1)
  EXPECT_NEAR(var->compute_equal("c_scales"), 0.4 / 0.625, 1e-12) << m;
  EXPECT_NEAR(var->compute_equal("c_interior"), 1.0, 1e-12) << m;
  const double eps = stretch_along_x(L);
  return var->compute_equal("c_force") / var->compute_equal("lx") / area / eps;
}

}    // namespace

TEST(ElasticSurfaces, BarInUniaxialTensionHasYoungsModulus)
{
  // the surface layer must carry the force of the bulk: within 0.2% at 5 and 7 planes
  for (int m : {2, 3}) {
    const double E_eff = bar_youngs_modulus(m, "pair_style mca");
    if (rank() == 0)
      std::printf("bar %dx%d planes: E_eff/E = %.4f\n", 2 * m + 1, 2 * m + 1, E_eff / E_TEST);
    EXPECT_NEAR(E_eff / E_TEST, 1.0, 0.002) << m;
  }
  // with the trace as measured, the surface elements overestimate their mean stress
  const double E_measured = bar_youngs_modulus(2, "pair_style mca surface_trace measured");
  if (rank() == 0)
    std::printf("bar 5x5 planes, trace as measured: E_eff/E = %.4f\n", E_measured / E_TEST);
  EXPECT_GT(E_measured / E_TEST, 1.02);
}

TEST(PairMCABonds, InterfaceBlockDecidesWhetherUnlikeMaterialsBond)
{
  // two halves of an fcc block: steel_like below, soft above; test_materials.mca declares their
  // interface 'bonded no', so no bond crosses the plane between them
  const std::string lib = std::string(MCA_SOURCE_DIR) + "/potentials/test_materials.mca";
  Lammps L;
  L.cmds({"units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary p p p",
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          "region box block 0 2 0 2 0 4",
          "create_box 2 box",
          "create_atoms 1 box",
          "region top block INF INF INF INF 2 INF",
          "set region top type 2",
          "set group all diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "pair_style mca",
          "pair_coeff * * " + lib + " steel_like soft",
          "timestep 1e-9",
          "compute nb all mca/atom nbond tscale",
          "compute total all reduce sum c_nb[1]",
          "compute scale all reduce min c_nb[2]",
          "thermo_style custom step c_total c_scale",
          "run 0 post no"});
  // 64 elements, 12 bonds each; at each of the two places where the halves meet (z = 2a and,
  // periodically, z = 0) the 8 elements of the plane on either side lose their 4 crossing bonds
  const double bond_ends = L.lmp()->input->variable->compute_equal("c_total");
  EXPECT_DOUBLE_EQ(bond_ends, 64 * 12 - 2 * 2 * 8 * 4);
  // their cells are closed as at a free surface, but the other half presses on them there: the
  // trace of their strain keeps its scale 1
  EXPECT_EQ(L.lmp()->input->variable->compute_equal("c_scale"), 1.0);
}

namespace {

// Hooke's law of the 2d approximations: xx and yy stress under uniaxial strain along x, and szz
struct Planar {
  double c11, c12, czz;
};

Planar planar_hooke(double nu, bool plane_stress)
{
  const double G = E_TEST / (2 * (1 + nu)), K = E_TEST / (3 * (1 - 2 * nu)), lambda = K - 2 * G / 3;
  if (plane_stress) {
    const double c = E_TEST / (1 - nu * nu);
    return {c, nu * c, 0.0};
  }
  return {lambda + 2 * G, lambda, lambda};
}

}    // namespace

TEST(ElasticModuli2d, PlaneStrainAndPlaneStressOnHexagonalDiscs)
{
  for (bool plane_stress : {false, true}) {
    for (double nu : {0.0, 0.3, 0.45}) {
      const Planar h = planar_hooke(nu, plane_stress);
      const double G = E_TEST / (2 * (1 + nu));
      const std::string settings = plane_stress ? "plane stress" : "plane strain";
      const Packing hex{"hex", "", 6, 4, 1};
      Response uni, shear, bi;
      {
        Lammps L;
        build_scene(L, hex, nu, settings);
        uni = deform(L, "uniaxial", 1e-7);
      }
      {
        Lammps L;
        build_scene(L, hex, nu, settings);
        shear = deform(L, "shear", 1e-7);
      }
      {
        Lammps L;
        build_scene(L, hex, nu, settings);
        bi = deform(L, "biaxial", 1e-7);
      }
      const double e = uni.strain[0], scale = h.c11 * e;
      if (rank() == 0)
        std::printf("2d %s nu=%g: sxx/c11e %.5f (syy-c12e)/c11e %.2e (szz-czze)/c11e %.2e G/G0 "
                    "%.5f biaxial %.5f\n",
                    settings.c_str(), nu, uni.stress[0] / scale,
                    (uni.stress[1] - h.c12 * e) / scale, (uni.stress[2] - h.czz * e) / scale,
                    shear.stress[3] / shear.strain[3] / G,
                    bi.stress[0] / ((h.c11 + h.c12) * bi.strain[0]));
      EXPECT_NEAR(uni.stress[0] / scale, 1.0, 0.005) << settings << " nu " << nu;
      EXPECT_NEAR((uni.stress[1] - h.c12 * e) / scale, 0.0, 0.005) << settings << " nu " << nu;
      EXPECT_NEAR((uni.stress[2] - h.czz * e) / scale, 0.0, 0.005) << settings << " nu " << nu;
      EXPECT_NEAR(shear.stress[3] / shear.strain[3] / G, 1.0, 0.005) << settings << " nu " << nu;
      EXPECT_NEAR(bi.stress[0] / ((h.c11 + h.c12) * bi.strain[0]), 1.0, 0.005)
          << settings << " nu " << nu;
    }
  }
}

TEST(ElasticSurfaces2d, StripInUniaxialTensionHasItsModulus)
{
  // hexagonal discs, periodic along x, free edges in y: uniaxial stress, sxx = E eps in plane
  // stress and E/(1 - nu^2) eps in plane strain (ezz = 0); the edge rows' cells have the trace
  // scale (1 - nu2)/(1 - nu2/2) (in-plane fabric 1/2 across the edge)
  const double nu = 0.3;
  const auto file = material_file(E_TEST, nu);
  for (bool plane_stress : {false, true}) {
    const double nu2 = plane_stress ? nu : nu / (1 - nu);
    const double modulus = plane_stress ? E_TEST : E_TEST / (1 - nu * nu);
    for (int m : {2, 4}) {
      Lammps L;
      L.cmds({"dimension 2", "units si", "atom_style mca", "atom_modify map array",
              "boundary p f p", "comm_modify vel yes", "lattice hex " + num(ELEMENT_D),
              "region box block 0 8 -2 " + std::to_string(m + 2) + " -0.5 0.5", "create_box 1 box",
              "region strip block 0 8 0 " + std::to_string(m) + " -0.5 0.5",
              "create_atoms 1 region strip", "set type 1 diameter " + num(ELEMENT_D),
              "neighbor 1e-5 bin",
              std::string("pair_style mca plane ") + (plane_stress ? "stress" : "strain"),
              "pair_coeff * * " + file + " m", "fix 1 all nve/sphere disc"});
      L.cmds(STRETCH_OUTPUT);
      L.cmds({"thermo_style custom step c_force c_cells c_scales", "thermo 1000", "run 0 post no"});
      auto *var = L.lmp()->input->variable;
      EXPECT_NEAR(var->compute_equal("c_scales"), (1 - nu2) / (1 - 0.5 * nu2), 1e-12);
      const double eps = stretch_along_x(L);
      const double E_eff = var->compute_equal("c_force") / var->compute_equal("c_cells") / eps;
      if (rank() == 0)
        std::printf("strip %s, %d rows: sxx/(modulus eps) = %.4f\n",
                    plane_stress ? "plane stress" : "plane strain", 2 * m + 1, E_eff / modulus);
      EXPECT_NEAR(E_eff / modulus, 1.0, 0.001) << m;
    }
  }
}

namespace {

// A packing of scripts/conforming_packing.py (unittest/data/NAME.data, volume 0: pair_style mca
// makes its cells and bonds at the first run), free boundaries, one elastic material.
void read_conforming_packing(Lammps &L, const std::string &name, double nu, bool planar,
                             const std::string &skin, const std::string &pair_options)
{
  if (planar) L.cmd("dimension 2");
  L.cmds({"units si", "atom_style mca", "atom_modify map array",
          planar ? "boundary f f p" : "boundary f f f", "comm_modify vel yes",
          "read_data " MCA_SOURCE_DIR "/unittest/data/" + name + ".data",
          "neighbor " + skin + " bin", "pair_style mca " + pair_options,
          "pair_coeff * * " + material_file(E_TEST, nu) + " m",
          planar ? "fix 1 all nve/sphere disc" : "fix 1 all nve/sphere", "timestep 1e-9"});
}

// the displacements of a uniaxial stress S along x (Hooke's law with E_TEST and nu), from the
// origin
void displace_for_uniaxial_stress(Lammps &L, double S, double nu, bool planar)
{
  L.cmds({"variable ux atom " + num(S / E_TEST) + "*x",
          "variable uy atom " + num(-nu * S / E_TEST) + "*y",
          "variable uz atom " + (planar ? std::string("0.0") : num(-nu * S / E_TEST) + "*z"),
          "displace_atoms all move v_ux v_uy v_uz units box", "run 0 post no"});
}

}    // namespace

TEST(ElasticSurfaces2d, ConformingPackingFillsItsBodyAndCarriesUniaxialStress)
{
  // unittest/data/conforming_plate.data: an 18 x 18 mm plate with a hole of radius 3 mm filled
  // by scripts/conforming_packing.py (examples/plate_hole/plate_conforming.geo, -setnumber a 3e-3
  // d 1e-3 X 9e-3 Yt 9e-3 Yb 9e-3). Its surface layer lies half a layer inside the outline, so the
  // cells fill the body; under an affine uniaxial stress along x (free edges along x) the two
  // regular layers along the straight edges, away from the corners, carry it, and the
  // irregular interior on average
  const double nu = 0.3, S = 1e7;
  Lammps L;
  read_conforming_packing(L, "conforming_plate", nu, true, "6e-4",
                          "plane stress thickness 1e-3 tolerance 0.45");
  L.cmds({"compute s all mca/atom sxx vol", "compute vsum all reduce sum c_s[2]",
          "region edges block -5.5e-3 5.5e-3 -7.5e-3 7.5e-3 INF INF side out units box",
          "region band block -5.5e-3 5.5e-3 INF INF INF INF units box",
          "region edgeband intersect 2 edges band", "group edge region edgeband",
          "region hole cylinder z 0 0 4.6e-3 INF INF side out units box",
          "region core block -7.5e-3 7.5e-3 -7.5e-3 7.5e-3 INF INF units box",
          "region inner intersect 2 core hole", "group inner region inner",
          "compute sedge edge reduce ave c_s[1]", "compute sinner inner reduce ave c_s[1]",
          "thermo_style custom step c_vsum c_sedge c_sinner", "run 0 post no"});
  auto equal = [&](const std::string &e) {
    return L.lmp()->input->variable->compute_equal(e);
  };
  const double body = (18e-3 * 18e-3 - M_PI * 9e-6) * 1e-3;
  EXPECT_NEAR(equal("c_vsum") / body, 1.0, 0.015);
  displace_for_uniaxial_stress(L, S, nu, true);
  EXPECT_GE(equal("count(edge)"), 20.0);
  EXPECT_NEAR(equal("c_sedge") / S, 1.0, 0.005);
  EXPECT_NEAR(equal("c_sinner") / S, 1.0, 0.002);
}

TEST(ElasticSurfaces, ConformingTetrahedralPackingFillsItsBodyAndCarriesUniaxialStress)
{
  // unittest/data/conforming_cube.data: an 8 mm cube filled by scripts/conforming_packing.py
  // from unittest/data/conforming_cube.geo (gmsh's surface nodes at spacing 1 mm, under them a
  // layer and an fcc interior, relaxed), bonded with the tolerance the tool prints. The surface
  // layer lies half a layer inside the faces, so the cells fill the cube; under an affine
  // uniaxial stress along x the nearly regular interior and the layers along the four faces
  // parallel to x carry it within 0.5% (issue 32; 0.14% low, 0.12% high). The faces depend on
  // the tolerance, through the face cells' trace scale
  const double nu = 0.3, S = 2e7;
  Lammps L;
  read_conforming_packing(L, "conforming_cube", nu, false, "1e-3", "tolerance 0.66");
  L.cmds({"compute s all mca/atom sxx vol", "compute vsum all reduce sum c_s[2]",
          "region core block 2e-3 6e-3 2e-3 6e-3 2e-3 6e-3 units box", "group core region core",
          "region outer block 1.2e-3 6.8e-3 1.2e-3 6.8e-3 1.2e-3 6.8e-3 side out units box",
          "region band block 2.5e-3 5.5e-3 INF INF INF INF units box",
          "region faces intersect 2 outer band", "group faces region faces",
          "compute score core reduce ave c_s[1]", "compute sfaces faces reduce ave c_s[1]",
          "thermo_style custom step c_vsum c_score c_sfaces", "run 0 post no"});
  auto equal = [&](const std::string &e) {
    return L.lmp()->input->variable->compute_equal(e);
  };
  const double volume = equal("c_vsum") / std::pow(8e-3, 3);
  displace_for_uniaxial_stress(L, S, nu, false);
  const double core = equal("c_score") / S, faces = equal("c_sfaces") / S;
  if (rank() == 0)
    std::printf("tetrahedral packing of a cube: cell volumes / cube %.4f; sxx / S interior %.4f "
                "(%g elements), surface layers %.4f (%g elements)\n",
                volume, core, equal("count(core)"), faces, equal("count(faces)"));
  EXPECT_NEAR(volume, 1.0, 0.005);
  EXPECT_GE(equal("count(faces)"), 100.0);
  EXPECT_NEAR(core, 1.0, 0.005);
  EXPECT_NEAR(faces, 1.0, 0.005);
}

TEST(ElasticSurfaces, FabricCorrectedStressOfAConformingPackingScattersLess)
{
  // the cube of the test above under the same affine uniaxial stress: the averaged stress (4)
  // of an irregular cell is sym(F S), F its bonds' fabric, and scatters from element to element
  // (rms 4% inside, 12% in the face layers); corrected for F (compute mca/atom cxx) a quarter of
  // that, the means within 0.5%
  const double nu = 0.3, S = 2e7;
  Lammps L;
  read_conforming_packing(L, "conforming_cube", nu, false, "1e-3", "tolerance 0.66");
  L.cmds({"compute s all mca/atom sxx cxx",
          "region core block 2e-3 6e-3 2e-3 6e-3 2e-3 6e-3 units box", "group core region core",
          "region outer block 1.2e-3 6.8e-3 1.2e-3 6.8e-3 1.2e-3 6.8e-3 side out units box",
          "region band block 2.5e-3 5.5e-3 INF INF INF INF units box",
          "region faces intersect 2 outer band", "group faces region faces",
          "variable raw2 atom (c_s[1]/" + num(S) + "-1)^2",
          "variable corrected2 atom (c_s[2]/" + num(S) + "-1)^2",
          "compute core core reduce ave c_s[1] c_s[2] v_raw2 v_corrected2",
          "compute faces faces reduce ave c_s[1] c_s[2] v_raw2 v_corrected2",
          "thermo_style custom step c_core[*] c_faces[*]", "run 0 post no"});
  displace_for_uniaxial_stress(L, S, nu, false);
  auto equal = [&](const std::string &e) {
    return L.lmp()->input->variable->compute_equal(e);
  };
  for (const std::string group : {"core", "faces"}) {
    const double raw_rms = std::sqrt(equal("c_" + group + "[3]"));
    const double corrected_rms = std::sqrt(equal("c_" + group + "[4]"));
    if (rank() == 0)
      std::printf("%s: sxx / S %.4f (rms deviation %.4f), corrected %.4f (%.4f)\n", group.c_str(),
                  equal("c_" + group + "[1]") / S, raw_rms, equal("c_" + group + "[2]") / S,
                  corrected_rms);
    EXPECT_NEAR(equal("c_" + group + "[2]") / S, 1.0, 0.005) << group;
    EXPECT_LT(corrected_rms, 0.3 * raw_rms) << group;
    EXPECT_LT(corrected_rms, group == "core" ? 0.015 : 0.035) << group;
  }
}

TEST(ElasticSurfaces, BalancedFaceCellsCarryTheImposedStressInBalance)
{
  // the cube of the tests above under the same affine uniaxial stress: the face cells of its
  // irregular faces are out of balance (the tangential part of their bonded area vector), and a
  // relaxation moves them off the field; pair_style mca surface_balance yes cancels that part,
  // and the face elements off the edges carry the field with less unbalanced force. It also
  // moves their reading of the imposed field (printed; doc/validation_surfaces.md)
  const double nu = 0.3, S = 2e7;
  double rms[2], reading[2];
  for (int balanced = 0; balanced < 2; balanced++) {
    Lammps L;
    read_conforming_packing(L, "conforming_cube", nu, false, "1e-3",
                            std::string("tolerance 0.66 surface_balance ") +
                                (balanced ? "yes" : "no"));
    L.cmds({"compute s all mca/atom sxx",
            "region outer block 1.2e-3 6.8e-3 1.2e-3 6.8e-3 1.2e-3 6.8e-3 side out units box",
            "region ymid block 2.5e-3 5.5e-3 1.0e-3 7.0e-3 INF INF units box",
            "region zmid block 2.5e-3 5.5e-3 INF INF 1.0e-3 7.0e-3 units box",
            "region offedges union 2 ymid zmid", "region faces intersect 2 outer offedges",
            "group faces region faces", "variable f2 atom fx*fx+fy*fy+fz*fz",
            "compute faces faces reduce ave c_s v_f2", "thermo_style custom step c_faces[*]",
            "run 0 post no"});
    displace_for_uniaxial_stress(L, S, nu, false);
    auto equal = [&](const std::string &e) {
      return L.lmp()->input->variable->compute_equal(e);
    };
    rms[balanced] = std::sqrt(equal("c_faces[2]")) / (S * 1e-6);
    reading[balanced] = equal("c_faces[1]") / S;
    if (rank() == 0)
      std::printf("surface_balance %s: %g face elements off the edges, rms force / (S d^2) %.4f, "
                  "mean sxx / S %.4f\n",
                  balanced ? "yes" : "no", equal("count(faces)"), rms[balanced], reading[balanced]);
  }
  // 0.22 -> 0.14 here (a bar's faces, farther from edges: 0.19 -> 0.08)
  EXPECT_LT(rms[1], 0.7 * rms[0]);
}

TEST(PairMCABonds, UnlikeElementsConserveMomentumAndAngularMomentum)
{
  // a free fcc block of two materials (G, K ten times apart) with diameters scattered by +-10%:
  // the splits (7)-(8) give both elements of a pair the same stresses, and the torques act at
  // q_ij and q_ji with q_ij + q_ji = r, so linear and angular momentum stay at their initial
  // values
  const std::string file = temp_path("two.mca");
  write_file(file,
             format("# UNITS: si\nmaterial hard\n density 7800\n E 2e11\n nu 0.3\n"
                    "material soft\n density 2000\n E 2e10\n nu 0.45\n"));
  Lammps L;
  L.cmds({"units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary f f f",
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          "region box block -2 6 -2 6 -2 6",
          "region body block 0 4 0 4 0 4",
          "create_box 2 box",
          "create_atoms 1 region body",
          "set type 1 type/fraction 2 0.4 4711",
          "variable dia atom " + num(ELEMENT_D) + "*(0.9+0.2*random(0,1,815))",
          "set group all diameter v_dia",
          "comm_modify vel yes",
          "neighbor 2e-4 bin",
          "pair_style mca tolerance 0.15",
          "pair_coeff * * " + file + " hard soft",
          "fix nve all nve/sphere",
          "timestep 5e-9",
          "compute nb all mca/atom nbond",
          "compute bonds all reduce sum c_nb",
          "compute erot all erotate/sphere",
          "variable px equal mass(all)*vcm(all,x)",
          "variable py equal mass(all)*vcm(all,y)",
          "variable lz equal angmom(all,z)",
          "thermo_style custom step c_bonds v_px v_lz",
          "thermo 100",
          "run 0 post no",
          "displace_atoms all random 5e-6 5e-6 5e-6 4711 units box",
          "set group all omega 2000 -1000 500",
          "run 0 post no"});
  auto *var = L.lmp()->input->variable;
  EXPECT_GT(var->compute_equal("c_bonds"), 1000.0);
  // total angular momentum about the centre of mass: orbital (angmom) plus the elements' spin
  // (nve/sphere: I = 0.4 m r^2)
  L.cmds({"compute om all property/atom omegax omegay omegaz",
          "variable spinx atom 0.4*mass*radius^2*c_om[1]",
          "variable spiny atom 0.4*mass*radius^2*c_om[2]",
          "variable spinz atom 0.4*mass*radius^2*c_om[3]", "compute sx all reduce sum v_spinx",
          "compute sy all reduce sum v_spiny", "compute sz all reduce sum v_spinz",
          "variable Lx equal angmom(all,x)+c_sx", "variable Ly equal angmom(all,y)+c_sy",
          "variable Lz equal angmom(all,z)+c_sz", "variable v2 atom mass*(vx*vx+vy*vy+vz*vz)",
          "compute mv2 all reduce sum v_v2",
          "thermo_style custom step c_bonds v_Lx v_Ly v_Lz c_mv2", "run 0 post no"});
  const double L0[3] = {var->compute_equal("v_Lx"), var->compute_equal("v_Ly"),
                        var->compute_equal("v_Lz")};
  const double Lscale = std::sqrt(L0[0] * L0[0] + L0[1] * L0[1] + L0[2] * L0[2]);
  L.cmd("run 300 post no");
  const double L1[3] = {var->compute_equal("v_Lx"), var->compute_equal("v_Ly"),
                        var->compute_equal("v_Lz")};
  for (int k = 0; k < 3; k++) EXPECT_NEAR(L1[k], L0[k], 1e-9 * Lscale) << "angular momentum " << k;
  // linear momentum: the centre of mass stays at rest, against the speeds the forces produce
  double vcm = 0;
  for (const char *q : {"vcm(all,x)", "vcm(all,y)", "vcm(all,z)"})
    vcm += std::fabs(var->compute_equal(q));
  const double vrms = std::sqrt(var->compute_equal("c_mv2") / var->compute_equal("mass(all)"));
  EXPECT_GT(vrms, 0.0);
  EXPECT_LT(vcm, 1e-9 * vrms) << "centre-of-mass speed against the rms speed";
  if (rank() == 0)
    std::printf("unlike elements: |dL|/|L| %.2e, vcm/vrms %.2e\n",
                std::fabs(L1[2] - L0[2]) / Lscale, vcm / vrms);
}

TEST(PairMCAKernels, ElementsAlikeTakeTheSymmetricFormsToRoundOff)
{
  // a block of one radius and one material runs the passes compiled for like elements; one
  // element's diameter changed by 1e-12 of it puts the whole scene on the general forms: the same
  // trajectory to round-off, elastic, elastic-plastic, and with fracture, friction and welding
  for (const char *material : {"m", "p", "f"}) {
    std::map<long, std::vector<double>> state[2];
    for (int general = 0; general < 2; general++) {
      Lammps L;
      perturbed_block(L, "on", material);
      if (general) L.cmd("set atom 1 diameter $(2*radius[1]*(1-1e-12):%.17g)");
      L.cmd("run 200 post no");
      state[general] = trajectory_state(L.lmp());
    }
    expect_same_trajectory(state[0], state[1], 1e-9, material);
  }
}
