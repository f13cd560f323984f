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

#include <cmath>
#include <fstream>
#include <iterator>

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
