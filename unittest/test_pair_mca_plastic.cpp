// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// Elastic-plastic elements: von Mises with Wilkins' radial return (9) and the pair consistency
// (10), against the continuum answers of homogeneous loading paths in periodic boxes.
#include "mca_scenes.h"

#include "domain.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <cmath>
#include <cstdio>

using namespace mca_test;

namespace {

// small-strain elastoplasticity: yield at a strain of 5e-4, paths to a few times that (the
// hypoelastic increments stiffen the response by about 3 eps at finite strain eps)
constexpr double E = 2e11, NU = 0.3, S0 = 1e8;

std::string plastic_file(const std::string &hardening, const std::string &extra = "")
{
  const std::string file = temp_path("plastic.mca");
  write_file(file,
             format("# UNITS: si\nmaterial m\n density 7800\n E %g\n nu %g\n yield %g\n%s\n%s", E,
                    NU, S0, hardening.c_str(), extra.c_str()));
  return file;
}

// a periodic box of cells^3 fcc cells filled with elements of type 1 (of ntypes), orthogonal or
// triclinic with zero tilt (which fix deform can shear)
void periodic_fcc(Lammps &L, int cells, int ntypes, bool orthogonal)
{
  const std::string n = std::to_string(cells);
  L.cmds({"units si", "atom_style mca", "atom_modify map array", "boundary p p p",
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          orthogonal ? "region box block 0 " + n + " 0 " + n + " 0 " + n
                     : "region box prism 0 " + n + " 0 " + n + " 0 " + n + " 0 0 0",
          "create_box " + std::to_string(ntypes) + " box", "create_atoms 1 box"});
}

// periodic fcc block of one plastic material, statically loaded (Cundall damping)
void plastic_block(Lammps &L, const std::string &file, bool orthogonal = true)
{
  periodic_fcc(L, 3, 1, orthogonal);
  L.cmds({"set type 1 diameter " + num(ELEMENT_D), "comm_modify vel yes", "neighbor 1e-5 bin",
          "pair_style mca", "pair_coeff * * " + file + " m", "timestep 2e-8",
          "fix nve all nve/sphere", "fix damp all damping/cundall 0.7 0.7",
          "compute s all mca/atom sxx syy szz sxy epl yviol",
          "compute m all reduce ave c_s[1] c_s[2] c_s[3] c_s[4] c_s[5]",
          "compute v all reduce max c_s[6]", "thermo_style custom step c_m[1] c_m[4] c_m[5]",
          "thermo 1000", "run 0 post no"});
}

double value(Lammps &L, const std::string &v)
{
  return L.lmp()->input->variable->compute_equal(v);
}

// uniaxial stress along x: strain rate on x, lateral stresses held at 0 by a barostat
void uniaxial(Lammps &L, double rate, int steps)
{
  L.cmds({"fix pull all deform 1 x erate " + num(rate) + " remap x",
          "fix lateral all press/berendsen y 0 0 2e-7 z 0 0 2e-7 couple none modulus 1.67e11",
          "run " + std::to_string(steps) + " post no", "unfix pull", "unfix lateral"});
}

double analytic_uniaxial(double eps, double H)
{
  const double ey = S0 / E;
  return eps < ey ? E * eps : S0 + E * H / (E + H) * (eps - ey);
}

}    // namespace

TEST(Plasticity, UniaxialStressWithLinearHardening)
{
  const double H = 5e9;
  Lammps L;
  plastic_block(L, plastic_file("hardening linear 5e9"));
  const double lx0 = value(L, "lx");
  double sigma_max = 0;
  for (int stage = 1; stage <= 2; stage++) {
    uniaxial(L, 5.0, 10000);    // to a log strain of 0.001, then 0.002
    L.cmd("run 0 post no");
    const double eps = std::log(value(L, "lx") / lx0), sigma = value(L, "c_m[1]");
    const double expected = analytic_uniaxial(eps, H);
    if (rank() == 0)
      std::printf("uniaxial stress eps %.5f: sigma %.6g analytic %.6g (%+.3f%%)\n", eps, sigma,
                  expected, 100 * (sigma / expected - 1));
    EXPECT_NEAR(sigma / expected, 1.0, 0.01) << "flow stress at strain " << eps;
    sigma_max = sigma;
  }
  // unloading is elastic with the input modulus (the small lateral stresses the barostat leaves
  // are accounted for through Hooke's law)
  const double eps1 = std::log(value(L, "lx") / lx0);
  const double lateral1 = value(L, "c_m[2]") + value(L, "c_m[3]");
  uniaxial(L, -5.0, 1000);
  L.cmd("run 0 post no");
  const double eps2 = std::log(value(L, "lx") / lx0), sigma2 = value(L, "c_m[1]");
  const double lateral2 = value(L, "c_m[2]") + value(L, "c_m[3]");
  const double unload_modulus = (sigma_max - sigma2 - NU * (lateral1 - lateral2)) / (eps1 - eps2);
  if (rank() == 0) std::printf("unloading modulus %.6g (input E %.6g)\n", unload_modulus, E);
  EXPECT_NEAR(unload_modulus / E, 1.0, 0.01);
  // reloading: elastic up to the hardened stress, then flow continues from there
  uniaxial(L, 5.0, 4000);
  L.cmd("run 0 post no");
  const double eps3 = std::log(value(L, "lx") / lx0), sigma3 = value(L, "c_m[1]");
  const double expected3 = sigma_max + E * H / (E + H) * (eps3 - eps1);
  if (rank() == 0)
    std::printf("reloaded to eps %.5f: sigma %.6g expected %.6g\n", eps3, sigma3, expected3);
  EXPECT_NEAR(sigma3 / expected3, 1.0, 0.01);
}

TEST(Plasticity, TensionAndShearYieldStressesDifferBySqrt3)
{
  // perfectly plastic: the plateau stresses of uniaxial tension and simple shear
  double tension, shear;
  {
    Lammps L;
    plastic_block(L, plastic_file(""));
    uniaxial(L, 5.0, 15000);
    L.cmd("run 0 post no");
    tension = value(L, "c_m[1]");
  }
  {
    Lammps L;
    plastic_block(L, plastic_file(""), false);
    L.cmds({"fix shear all deform 1 xy erate 10 remap x", "run 15000 post no", "unfix shear",
            "run 0 post no"});
    shear = value(L, "c_m[4]");
  }
  if (rank() == 0)
    std::printf("yield in tension %.6g, in shear %.6g, ratio %.5f (sqrt3 = %.5f)\n", tension, shear,
                tension / shear, std::sqrt(3.0));
  EXPECT_NEAR(tension / S0, 1.0, 0.01);
  EXPECT_NEAR(tension / shear / std::sqrt(3.0), 1.0, 0.01);
}

TEST(Plasticity, WilkinsConditionsForUnlikeNeighbours)
{
  // a random mixture of two plastic materials whose G and K differ by a factor c, sheared: the
  // averaged stress of a yielding element ends off its yield surface by yviol after (10)
  for (double contrast : {10.0, 100.0}) {
    const std::string file = temp_path("mix.mca");
    write_file(file,
               format("# UNITS: si\nmaterial hard\n density 7800\n E %g\n nu 0.3\n yield 4e8\n"
                      "material soft\n density 7800\n E %g\n nu 0.3\n yield %g\n",
                      E, E / contrast, 4e8 / contrast));
    Lammps L;
    periodic_fcc(L, 3, 2, false);
    L.cmds({"set type 1 type/fraction 2 0.5 4711", "set group all diameter " + num(ELEMENT_D),
            "comm_modify vel yes", "neighbor 1e-4 bin", "pair_style mca",
            "pair_coeff * * " + file + " hard soft", "timestep 2e-8", "fix nve all nve/sphere",
            "fix damp all damping/cundall 0.7 0.7", "compute s all mca/atom yviol epl",
            "variable a atom abs(c_s[1])", "compute v all reduce max v_a",
            "compute e all reduce max c_s[2]", "thermo_style custom step c_v c_e", "thermo 1000",
            "run 0 post no", "fix shear all deform 1 xy erate 10 remap x", "run 20000 post no"});
    const double viol = value(L, "c_v"), epl = value(L, "c_e");
    if (rank() == 0)
      std::printf("G, K contrast %g: largest |yield violation| %.3e at plastic strain %.4f\n",
                  contrast, viol, epl);
    EXPECT_GT(epl, 0.0005);    // the mixture did flow
    EXPECT_LT(viol, 1e-3);
  }
}

TEST(Plasticity, BadPlasticInputIsAClearError)
{
  Lammps L;
  L.cmds({"units si", "atom_style mca", "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          "region box block 0 2 0 2 0 2", "create_box 1 box", "create_atoms 1 box",
          "comm_modify vel yes", "pair_style mca"});
  EXPECT_LAMMPS_ERROR(L, "pair_coeff * * " + plastic_file("hardening table missing.tab") + " m",
                      "cannot open hardening table .*missing.tab");
}

TEST(Plasticity, PlaneStrainPureShearYieldsAtTheVonMisesStress)
{
  // 2d hexagonal discs in plane strain, perfectly plastic, stretched along x and shortened
  // along y at equal rates: szz stays at the mean of the in-plane stresses and the flow stress
  // is (sxx - syy)/2 = yield/sqrt(3)
  Lammps L;
  const auto file = plastic_file("");
  L.cmds({"dimension 2",
          "units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary p p p",
          "lattice hex " + num(ELEMENT_D),
          "region box block 0 6 0 4 -0.5 0.5",
          "create_box 1 box",
          "create_atoms 1 box",
          "set type 1 diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "pair_style mca plane strain",
          "pair_coeff * * " + file + " m",
          "timestep 2e-8",
          "fix nve all nve/sphere disc",
          "fix damp all damping/cundall 0.7 0.7",
          "compute s all mca/atom sxx syy szz epl",
          "compute m all reduce ave c_s[1] c_s[2] c_s[3] c_s[4]",
          "thermo_style custom step c_m[1] c_m[2] c_m[3]",
          "thermo 1000",
          "run 0 post no",
          "fix pull all deform 1 x erate 5 y erate -5 remap x",
          "run 15000 post no",
          "unfix pull",
          "run 0 post no"});
  const double sxx = value(L, "c_m[1]"), syy = value(L, "c_m[2]"), szz = value(L, "c_m[3]");
  const double flow = 0.5 * (sxx - syy);
  if (rank() == 0)
    std::printf("plane strain pure shear: (sxx-syy)/2 = %.6g, yield/sqrt3 = %.6g, szz %.4g, "
                "(sxx+syy)/2 %.4g, epl %.4g\n",
                flow, S0 / std::sqrt(3.0), szz, 0.5 * (sxx + syy), value(L, "c_m[4]"));
  EXPECT_GT(value(L, "c_m[4]"), 1e-3);
  EXPECT_NEAR(flow / (S0 / std::sqrt(3.0)), 1.0, 0.01);
  EXPECT_NEAR(szz - 0.5 * (sxx + syy), 0.0, 0.01 * S0);
}

TEST(Plasticity, PlaneStressUniaxialTensionAndShear)
{
  // 2d plane stress (szz = 0 through the return): uniaxial stress along x (the barostat holds
  // syy at 0) follows the 1d hardening curve, and simple shear flows at yield/sqrt(3)
  const double H = 5e9;
  const auto scene = [&](Lammps &L, const std::string &hardening, bool prism) {
    L.cmds({"dimension 2",
            "units si",
            "atom_style mca",
            "atom_modify map array",
            "boundary p p p",
            "lattice hex " + num(ELEMENT_D),
            prism ? "region box prism 0 6 0 4 -0.5 0.5 0 0 0" : "region box block 0 6 0 4 -0.5 0.5",
            "create_box 1 box",
            "create_atoms 1 box",
            "set type 1 diameter " + num(ELEMENT_D),
            "comm_modify vel yes",
            "neighbor 1e-5 bin",
            "pair_style mca plane stress",
            "pair_coeff * * " + plastic_file(hardening) + " m",
            "timestep 2e-8",
            "fix nve all nve/sphere disc",
            "fix damp all damping/cundall 0.7 0.7",
            "compute s all mca/atom sxx syy szz sxy epl",
            "compute m all reduce ave c_s[1] c_s[2] c_s[3] c_s[4] c_s[5]",
            "thermo_style custom step c_m[1] c_m[2] c_m[4]",
            "thermo 1000",
            "run 0 post no"});
  };
  {
    Lammps L;
    scene(L, "hardening linear 5e9", false);
    const double lx0 = value(L, "lx");
    L.cmds({"fix pull all deform 1 x erate 5 remap x",
            "fix lateral all press/berendsen y 0 0 2e-7 modulus 1.67e11", "run 20000 post no",
            "unfix pull", "unfix lateral", "run 0 post no"});
    const double eps = std::log(value(L, "lx") / lx0), sigma = value(L, "c_m[1]");
    const double expected = analytic_uniaxial(eps, H);
    if (rank() == 0)
      std::printf(
          "plane stress uniaxial eps %.5f: sigma %.6g analytic %.6g (%+.3f%%), syy %.3g szz %.3g\n",
          eps, sigma, expected, 100 * (sigma / expected - 1), value(L, "c_m[2]"),
          value(L, "c_m[3]"));
    EXPECT_GT(value(L, "c_m[5]"), 1e-3);
    EXPECT_NEAR(sigma / expected, 1.0, 0.01);
    EXPECT_EQ(value(L, "c_m[3]"), 0.0);
  }
  {
    Lammps L;
    scene(L, "", true);
    L.cmds({"fix shear all deform 1 xy erate 10 remap x", "run 15000 post no", "unfix shear",
            "run 0 post no"});
    const double tau = value(L, "c_m[4]");
    if (rank() == 0)
      std::printf("plane stress shear flow %.6g, yield/sqrt3 %.6g\n", tau, S0 / std::sqrt(3.0));
    EXPECT_NEAR(tau / (S0 / std::sqrt(3.0)), 1.0, 0.01);
  }
}

TEST(Plasticity, TabulatedHardeningFromAFile)
{
  // a table that states the linear law of 5 GPa must give the linear law's flow stress
  const std::string table = "hardening_linear.tab";
  write_file(table,
             format("# plastic strain, yield stress (Pa)\n0 %g\n0.01 %g\n1.0 %g\n", S0,
                    S0 + 5e9 * 0.01, S0 + 5e9));
  double flow[2];
  const std::string laws[2] = {"hardening linear 5e9", "hardening table " + table};
  for (int k = 0; k < 2; k++) {
    const std::string file = temp_path("law" + std::to_string(k) + ".mca");
    // a table gives the yield stress itself: no 'yield' line with it
    write_file(file,
               format("# UNITS: si\nmaterial m\n density 7800\n E %g\n nu %g\n%s%s\n", E, NU,
                      k == 0 ? "yield 1e8\n" : "", laws[k].c_str()));
    Lammps L;
    plastic_block(L, file);
    uniaxial(L, 5.0, 10000);
    L.cmd("run 0 post no");
    flow[k] = value(L, "c_m[1]");
  }
  if (rank() == 0) std::printf("flow stress linear %.9g, table %.9g\n", flow[0], flow[1]);
  EXPECT_GT(flow[0], S0);
  EXPECT_NEAR(flow[1] / flow[0], 1.0, 1e-9);
  if (rank() == 0) std::remove(table.c_str());
}

TEST(Plasticity, IrregularPackingFlowsOnItsYieldSurfaceWithTheHomogeneousPlasticStrain)
{
  // polydisperse, displaced fcc: the trial stresses of the elements scatter, and the pair
  // consistency (10) has to return the yielding elements onto their own yield surfaces, not
  // inside them. The paper's rule (each pair returned with the smaller M of its two elements)
  // leaves the stress intensity 0.58% below yield on average here and the plastic strain 29%
  // short of the homogeneous flow's; the mean of the two elements' returns 0.30% and 0.5%.
  Lammps L;
  periodic_fcc(L, 4, 1, false);
  L.cmds({"displace_atoms all random 1e-4 1e-4 1e-4 4711 units box",
          "variable dia atom " + num(ELEMENT_D) + "*(0.85+0.3*random(0,1,815))",
          "set group all diameter v_dia",
          "comm_modify vel yes",
          "neighbor 4e-4 bin",
          "pair_style mca tolerance 0.3",
          "pair_coeff * * " + plastic_file("") + " m",
          "timestep 1.5e-8",
          "fix nve all nve/sphere",
          "fix damp all damping/cundall 0.7 0.7",
          "compute s all mca/atom sint epl",
          "variable sint_over_sy atom c_s[1]/" + num(S0),
          "compute sint all reduce ave v_sint_over_sy",
          "compute sint_min all reduce min v_sint_over_sy",
          "compute epl all reduce ave c_s[2]",
          "compute r all mca/atom sint yviol",
          "variable off atom (c_r[2]!=0)*abs(c_r[1]/" + num(S0) + "-1-c_r[2])",
          "compute off all reduce max v_off",
          "variable yielded atom c_r[2]!=0",
          "compute returned all reduce sum v_yielded",
          "thermo_style custom step c_sint c_sint_min c_epl c_off",
          "thermo 1000",
          "run 0 post no",
          "fix shear all deform 1 xy erate 20 remap x",
          "run 20000 post no"});
  const double sint = value(L, "c_sint"), sint_min = value(L, "c_sint_min");
  const double epl = value(L, "c_epl");
  // past the shear strain of yield, S0 / (sqrt3 G), the shear flows: epl = the excess / sqrt3
  const double gamma = 20.0 * 20000 * 1.5e-8, gamma_y = 2 * (1 + NU) * S0 / (std::sqrt(3.0) * E);
  const double expected_epl = (gamma - gamma_y) / std::sqrt(3.0);
  if (rank() == 0)
    std::printf("irregular packing in shear: stress intensity / yield mean %.5f, min %.5f; "
                "mean epl %.5f (homogeneous flow %.5f)\n",
                sint, sint_min, epl, expected_epl);
  EXPECT_GT(sint, 0.996);
  EXPECT_LE(sint, 1.0 + 1e-6);
  EXPECT_GT(sint_min, 0.8);
  EXPECT_NEAR(epl / expected_epl, 1.0, 0.03);

  // yviol is of the last evaluation of the forces, also when it is asked again at the same step
  // (here after a displacement and run 0): (sint - yield) / yield of the elements that returned
  const double before = value(L, "c_off");
  L.cmds({"unfix shear", "displace_atoms all random 1e-7 1e-7 1e-7 99 units box", "run 0 post no"});
  const double after = value(L, "c_off"), returned = value(L, "c_returned");
  if (rank() == 0)
    std::printf("yviol against sint: %.2e, after a displacement at the same step %.2e (%g "
                "elements returned)\n",
                before, after, returned);
  EXPECT_GT(returned, 10.0);
  EXPECT_LT(before, 1e-9);
  EXPECT_LT(after, 1e-9);
}
