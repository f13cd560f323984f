// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// Ordinary LAMMPS workflows with pair_style mca: NULL materials standalone and under hybrid,
// and minimize refused with a reason.
#include "mca_scenes.h"

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>

using namespace mca_test;

namespace {

double equal(Lammps &L, const std::string &expr)
{
  return L.lmp()->input->variable->compute_equal(expr);
}

// a periodic fcc block whose upper half is atom type 2, moving
void two_type_block(Lammps &L)
{
  L.cmds({"units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary p p p",
          "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D),
          "region box block 0 3 0 3 0 4",
          "create_box 2 box",
          "create_atoms 1 box",
          "region top block INF INF INF INF 2 INF",
          "set region top type 2",
          "set type * diameter " + num(ELEMENT_D),
          "comm_modify vel yes",
          "neighbor 1e-5 bin",
          "fix nve all nve/sphere",
          "timestep 1e-8",
          "velocity all create 1e-3 4321 dist gaussian",
          "group top type 2",
          "compute nb all mca/atom nbond",
          "compute nbtop top reduce max c_nb",
          "compute nbbot all reduce max c_nb",
          "thermo_style custom step pe c_nbtop c_nbbot"});
}

}    // namespace

TEST(Workflows, NullMaterialDoesNotInteractStandalone)
{
  Lammps L;
  two_type_block(L);
  L.cmds({"pair_style mca", "pair_coeff * * " + material_file(2e11, 0.3) + " m NULL",
          "variable fabs atom abs(fx)+abs(fy)+abs(fz)", "compute ftop top reduce max v_fabs",
          "run 20 post no"});
  EXPECT_EQ(equal(L, "c_nbtop"), 0.0);
  EXPECT_EQ(equal(L, "c_nbbot"), 12.0);
  EXPECT_EQ(equal(L, "c_ftop"), 0.0);
}

TEST(Workflows, NullMaterialUnderHybrid)
{
  Lammps L;
  two_type_block(L);
  L.cmds({"pair_style hybrid mca zero " + num(ELEMENT_D),
          "pair_coeff * * mca " + material_file(2e11, 0.3) + " m NULL", "pair_coeff 1 2 zero",
          "pair_coeff 2 2 zero", "run 20 post no"});
  EXPECT_EQ(equal(L, "c_nbtop"), 0.0);
  EXPECT_EQ(equal(L, "c_nbbot"), 12.0);
}

TEST(Workflows, MinimizeIsRefusedWithAReason)
{
  Lammps L;
  build_scene(L, {"fcc", "", 2, 2, 2}, 0.3);
  EXPECT_LAMMPS_ERROR(L, "minimize 0 1e-8 100 1000", "does not support minimize.*damping");
}

// a spin that is not a number (set here through the API: no command takes one) makes forces
// that are not numbers: the run stops at its setup and names the element
TEST(Workflows, ForceThatIsNotANumberIsAnError)
{
  Lammps L;
  build_scene(L, {"fcc", "", 2, 2, 2}, 0.3);
  L.cmd("run 0 post no");
  auto *atom = L.lmp()->atom;
  const int i = atom->map(5);
  if (i >= 0 && i < atom->nlocal) atom->omega[i][2] = std::nan("");
  EXPECT_LAMMPS_ERROR(L, "run 0 post no", "the force on element [0-9]+ is not a number at step 0");
}

// A run far above its stable time step (dtfactor raised past the style's limit) stops with an
// error once an element changes its volume by half in a step, before its positions grow so far
// that LAMMPS' binning fails (which crashed it before)
TEST(Workflows, UnstableRunIsAnError)
{
  Lammps L;
  build_scene(L, {"fcc", "", 2, 2, 2}, 0.3);
  L.cmds({"pair_style mca dtfactor 10", "pair_coeff * * " + material_file(2e11, 0.3) + " m",
          "run 0 post no", "velocity all create 1 4711 loop geom",
          "variable vx atom 1e-3*random(-1,1,123)", "velocity all set v_vx NULL NULL",
          "timestep $(1.5e-3/sqrt((2e11/(3*(1-0.6))+4*2e11/(6*1.3))/7800))"});
  EXPECT_LAMMPS_ERROR(L, "run 3000 post no",
                      "element [0-9]+ \\(the first by atom ID\\) changed its volume by more "
                      "than 0.5 in step [0-9]+: the run is unstable");
}

TEST(Workflows, MessagesNameTheCause)
{
  const auto file = material_file(2e11, 0.3);
  // create_atoms leaves diameter 1: the elements do not fit the millimetre box
  {
    Lammps L;
    L.cmds({"units si", "atom_style mca", "boundary p p p",
            "lattice fcc " + num(std::sqrt(2.0) * ELEMENT_D), "region box block 0 3 0 3 0 3",
            "create_box 1 box", "create_atoms 1 box", "comm_modify vel yes", "neighbor 1e-5 bin",
            "pair_style mca", "pair_coeff * * " + file + " m", "fix nve all nve/sphere",
            "timestep 1e-8"});
    EXPECT_LAMMPS_ERROR(L, "run 0", "diameter 1 exceeds the box.*set type N diameter D");
  }
  // a skin too small names the skin needed; one far too large is worth a warning where contacts
  // are searched for
  {
    Lammps L;
    build_scene(L, {"fcc", "", 2, 2, 2}, 0.3, "contact yes");
    L.cmd("neighbor 1e-6 bin");
    EXPECT_LAMMPS_ERROR(L, "run 0", "exceeds the neighbor skin 1e-06.*to at least 1e-05");
    const std::string log = temp_path("skin.log");
    L.cmds({"neighbor 1e-3 bin", "log " + log, "run 0 post no", "log none"});
    if (rank() == 0) {
      std::ifstream in(log);
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      EXPECT_THAT(text,
                  ::testing::ContainsRegex("WARNING: Pair style mca: the neighbor skin 0.001 "
                                           "is 100% of the smallest element diameter"));
    }
  }
}

// Inputs that crashed the package (memory corruption in the exchange and the binning, once the
// ghost cutoff grew mid-run without new bins) stop with an error that names the cause, on any
// number of ranks.
TEST(Workflows, FarMovesAreErrorsNotCrashes)
{
  const auto block = [](Lammps &L) {
    build_scene(L, {"fcc", "", 4, 4, 4}, 0.3);
    L.cmds({"velocity all create 1e15 1 dist gaussian", "run 20 post no"});
  };
  // 1.6 km/s on 1 mm steel elements (the README's input): the explicit step cannot follow
  {
    Lammps L;
    L.cmds({"units si", "atom_style mca", "lattice fcc 1.4142e-3", "region box block 0 6 0 6 0 6",
            "create_box 1 box", "create_atoms 1 box", "set type 1 diameter 1e-3",
            "comm_modify vel yes", "neighbor 1e-5 bin", "pair_style mca",
            "pair_coeff * * " + material_file(2e11, 0.3) + " m", "fix 1 all nve/sphere",
            "timestep 5e-8", "run 0 post no", "velocity all create 1e24 1 dist gaussian"});
    EXPECT_LAMMPS_ERROR(L, "run 1000 post no", "changed its volume by more than 0.5 in step");
  }
  // one element moved by 3.7 mm, beyond its partners and the ghost cutoff
  {
    Lammps L;
    block(L);
    L.cmds({"group one id 100", "displace_atoms one move 0.0021213 0.0021213 0.0021213 units box"});
    EXPECT_LAMMPS_ERROR(L, "run 10 post no",
                        "a command moved elements far from their bonded partners|reaches beyond "
                        "the ghost atoms of this rank .* an element was moved far");
  }
  // the bonded box stretched by half at once
  {
    Lammps L;
    block(L);
    L.cmd("change_box all x scale 1.5 remap");
    EXPECT_LAMMPS_ERROR(L, "run 20 post no",
                        "changed its volume by more than 0.5 since the last step \\(the bond "
                        "of elements [0-9]+ and [0-9]+ changed its length by .*%\\): a command "
                        "moved elements far from their bonded partners");
  }
}

// A strain that is not a number names its cause, not the time step.
TEST(Workflows, NotANumberIsNamedAsSuch)
{
  Lammps L;
  build_scene(L, {"fcc", "", 3, 3, 3}, 0.3);
  L.cmd("run 0 post no");
  auto *atom = L.lmp()->atom;
  const int i = atom->map(5);
  if (i >= 0 && i < atom->nlocal) atom->v[i][0] = std::nan("");
  EXPECT_LAMMPS_ERROR(L, "run 10 post no", "strain that is not a number");
}

// Every LAMMPS unit style is right or refused: the same steel block in motion (1 mm elements,
// 0.1 m/s) in si, cgs, micro and nano gives the same energy and stresses, converted; real,
// metal and electron, whose pressure is not force per area, are refused with the styles that
// work.
TEST(Workflows, UnitStylesAreRightOrRefused)
{
  struct Units {
    const char *name;
    double length, mass, time;    // one metre, kilogram and second in the style's units
  };
  const Units styles[] = {
      {"si", 1, 1, 1}, {"cgs", 1e2, 1e3, 1}, {"micro", 1e6, 1e15, 1e6}, {"nano", 1e9, 1e21, 1e9}};
  // energy, largest shear stress and stress intensity, in si (the normal stresses of this shear
  // flow are a residual of cancelling pair terms, equal only to round-off of the shear stress)
  std::vector<std::array<double, 3>> results;
  for (const Units &u : styles) {
    const double pressure = u.mass / (u.length * u.time * u.time),
                 energy = u.mass * u.length * u.length / (u.time * u.time);
    const std::string file = temp_path(std::string("units_") + u.name + ".mca");
    write_file(file,
               format("# UNITS: %s\nmaterial m\n  density %.17g\n  E %.17g\n  nu 0.3\n"
                      "  yield %.17g\n",
                      u.name, 7800 * u.mass / std::pow(u.length, 3), 2e11 * pressure,
                      2e8 * pressure));
    Lammps L;
    const double d = 1e-3 * u.length, v = 0.1 * u.length / u.time;
    L.cmds({std::string("units ") + u.name,
            "atom_style mca",
            "boundary p p p",
            "lattice fcc " + num(std::sqrt(2.0) * d) + " origin 0 0 0",
            "region box block 0 3 0 3 0 3",
            "create_box 1 box",
            "create_atoms 1 box",
            "set type 1 diameter " + num(d),
            "comm_modify vel yes",
            "neighbor " + num(1e-2 * d) + " bin",
            "pair_style mca",
            "pair_coeff * * " + file + " m",
            "fix 1 all nve/sphere",
            "timestep " + num(2e-8 * u.time),
            "run 0 post no",
            "variable vx atom " + num(v) + "*sin(2*PI*y/ly)",
            "velocity all set v_vx NULL NULL",
            "compute s all mca/atom sxy sint",
            "compute ss all reduce max c_s[1] c_s[2]",
            "thermo_style custom step pe c_ss[1] c_ss[2]",
            "run 100 post no"});
    results.push_back(
        {equal(L, "pe") / energy, equal(L, "c_ss[1]") / pressure, equal(L, "c_ss[2]") / pressure});
  }
  for (size_t u = 1; u < results.size(); u++)
    for (int k = 0; k < 3; k++)
      EXPECT_NEAR(results[u][k] / results[0][k], 1.0, 1e-9) << styles[u].name << " value " << k;
  for (const char *refused : {"real", "metal", "electron"}) {
    Lammps L;
    L.cmds({std::string("units ") + refused, "atom_style mca", "region box block 0 1 0 1 0 1",
            "create_box 1 box"});
    EXPECT_LAMMPS_ERROR(L, "pair_style mca",
                        std::string("does not support units ") + refused +
                            ".*use units si, cgs, micro, nano or lj");
  }
}

// A skin of exactly tolerance x d is enough, whatever the rounding of that product (0.01 x 1e-4
// is 1.0000000000000002e-06 in doubles).
TEST(Workflows, SkinOfToleranceTimesDiameterIsEnough)
{
  Lammps L;
  L.cmds({"units si", "atom_style mca", "lattice fcc " + num(std::sqrt(2.0) * 1e-4),
          "region box block 0 2 0 2 0 2", "create_box 1 box", "create_atoms 1 box",
          "set type 1 diameter 1e-4", "comm_modify vel yes", "neighbor 1e-6 bin", "pair_style mca",
          "pair_coeff * * " + material_file(2e11, 0.3) + " m", "fix 1 all nve/sphere",
          "timestep 1e-9"});
  EXPECT_EQ(L.error_of("run 0 post no"), "");
}
