// MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
// SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
//
// fix mca/pressure: a pressure on the open sides of surface elements enters their averaged
// stress and their strain trace, so that a pressed slab is in the continuum's uniaxial strain up
// to its surface elements; the pressure the elements carry goes through restart files.
#include "mca_scenes.h"

#include "input.h"
#include "lammps.h"
#include "variable.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace mca_test;

namespace {

constexpr double E = 2e11, NU = 0.3, PRESSURE = 1e7;
const double G = E / (2 * (1 + NU)), LAMBDA = E * NU / ((1 + NU) * (1 - 2 * NU));

double equal(Lammps &L, const std::string &expr)
{
  return L.lmp()->input->variable->compute_equal(expr);
}

// the elements of a slab's two faces normal to y: group faces
const std::vector<std::string> FACE_GROUPS = {
    "variable top equal bound(all,ymax)",
    "variable bottom equal bound(all,ymin)",
    "region top block INF INF $(v_top-1e-4) INF INF INF units box",
    "region bottom block INF INF INF $(v_bottom+1e-4) INF INF units box",
    "group top region top",
    "group bottom region bottom",
    "group faces union top bottom"};

// A slab free in y (3d: fcc, 8 planes; 2d: hexagonal discs, 11 rows), periodic across, its two
// faces pressed by `load` (a command on group faces); bonded at a first run
void pressed_slab(Lammps &L, bool planar, const std::string &plane, const std::string &load)
{
  if (planar) L.cmd("dimension 2");
  L.cmds({"units si", "atom_style mca", "atom_modify map array", "boundary p f p",
          "comm_modify vel yes",
          planar ? "lattice hex " + num(ELEMENT_D) : "lattice fcc " + num(std::sqrt(2) * ELEMENT_D),
          planar ? "region box block 0 8 -2 8 -0.5 0.5" : "region box block 0 3 -1 5 0 3",
          "create_box 1 box",
          planar ? "region slab block 0 8 0 5 -0.5 0.5" : "region slab block 0 3 0 3.9 0 3",
          "create_atoms 1 region slab", "set type 1 diameter " + num(ELEMENT_D),
          "neighbor 1e-5 bin", "pair_style mca" + (planar ? " plane " + plane : ""),
          "pair_coeff * * " + material_file(E, NU) + " m", "timestep 1e-9",
          planar ? "fix 1 all nve/sphere disc" : "fix 1 all nve/sphere", "run 0 post no"});
  L.cmds(FACE_GROUPS);
  L.cmd(load);
}

// uniaxial strain across the slab for the normal stress -P, with lambda2 and M of the slab's
// (plane) elasticity; run 0 evaluates the stresses and forces
void strain_for_pressure(Lammps &L, double modulus)
{
  L.cmds({"variable uy atom " + num(-PRESSURE / modulus) + "*(y-0.5*(v_top+v_bottom))",
          "displace_atoms all move 0 v_uy 0 units box", "compute s all mca/atom sxx syy",
          "variable fy atom abs(fy)", "compute fmax all reduce max v_fy",
          "compute smin all reduce min c_s[1] c_s[2]", "compute smax all reduce max c_s[1] c_s[2]",
          "thermo_style custom step c_fmax c_smin[1] c_smin[2] c_smax[1] c_smax[2]",
          "run 0 post no"});
}

struct SlabCase {
  bool planar;
  std::string plane;
  double lambda2;    // the Lame constant of the in-plane (3d: the) elasticity
  double face;       // the area of the slab's face per surface element (m^2)
};

}    // namespace

TEST(Pressure, PressedSlabCarriesUniaxialStrainUpToItsSurfaceElements)
{
  // the exact state: syy = -P everywhere, sxx = -lambda2/M P, and no net force on any element
  const double l2_stress = 2 * G * LAMBDA / (LAMBDA + 2 * G);
  const double fcc_face = 0.5 * 2 * ELEMENT_D * ELEMENT_D;    // a^2/2, a = sqrt2 d
  for (const SlabCase &c :
       {SlabCase{false, "", LAMBDA, fcc_face}, SlabCase{true, "strain", LAMBDA, ELEMENT_D * 1.0},
        SlabCase{true, "stress", l2_stress, ELEMENT_D * 1.0}}) {
    Lammps L;
    pressed_slab(L, c.planar, c.plane, "fix p faces mca/pressure " + num(PRESSURE));
    const double M = c.lambda2 + 2 * G;
    strain_for_pressure(L, M);
    const std::string what = c.planar ? "2d plane " + c.plane : "3d";
    const double lateral = -c.lambda2 / M * PRESSURE;
    EXPECT_NEAR(equal(L, "c_smin[2]") / -PRESSURE, 1.0, 1e-4) << what;
    EXPECT_NEAR(equal(L, "c_smax[2]") / -PRESSURE, 1.0, 1e-4) << what;
    EXPECT_NEAR(equal(L, "c_smin[1]") / lateral, 1.0, 1e-4) << what;
    EXPECT_NEAR(equal(L, "c_smax[1]") / lateral, 1.0, 1e-4) << what;
    EXPECT_LT(equal(L, "c_fmax") / (PRESSURE * c.face), 1e-4) << what;
    // the fix's force on the top face is the pressure times its area, into the body
    EXPECT_NEAR(equal(L, "f_p[2]"), 0.0, 1e-9 * PRESSURE * c.face);
    if (rank() == 0)
      std::printf("%s: surface syy/-P %.6f, sxx/(-lambda2/M P) %.6f, max |f|/(P A) %.2g\n",
                  what.c_str(), equal(L, "c_smax[2]") / -PRESSURE, equal(L, "c_smax[1]") / lateral,
                  equal(L, "c_fmax") / (PRESSURE * c.face));
  }
}

TEST(Pressure, FixAddforceOfTheSameForceLeavesTheSurfaceStressShort)
{
  // the same force per face element as fix addforce: in balance, but the averaged stress of the
  // surface elements lacks the pressure on their open side, and their mean stress is off
  Lammps L;
  const double face = ELEMENT_D * ELEMENT_D;
  pressed_slab(L, false, "",
               "variable push atom " + num(PRESSURE * face) + "*(2*(y<0.5*(v_top+v_bottom))-1)");
  L.cmd("fix p faces addforce 0 v_push 0");
  strain_for_pressure(L, LAMBDA + 2 * G);
  if (rank() == 0)
    std::printf("fix addforce: surface syy/-P %.4f\n", equal(L, "c_smax[2]") / -PRESSURE);
  EXPECT_GT(equal(L, "c_smax[2]") / -PRESSURE, 0.0);
  EXPECT_LT(equal(L, "c_smax[2]") / -PRESSURE, 0.95);
}

TEST(Pressure, ThePressureTheElementsCarryGoesThroughARestart)
{
  // a restart at a constant pressure continues without a second pressure increment: run 0
  // after it gives the stresses before it
  const std::string file = temp_path("pressure.restart");
  double before[2];
  {
    Lammps L;
    pressed_slab(L, false, "", "fix p faces mca/pressure " + num(PRESSURE));
    L.cmds({"compute s all mca/atom syy", "compute smin all reduce min c_s",
            "thermo_style custom step c_smin", "run 50 post no"});
    before[0] = equal(L, "c_smin");
    L.cmd("write_restart " + file);
    L.cmd("run 0 post no");
    before[1] = equal(L, "c_smin");
  }
  Lammps L;
  L.cmds({"read_restart " + file, "neighbor 1e-5 bin", "pair_style mca",
          "pair_coeff * * " + material_file(E, NU) + " m", "fix 1 all nve/sphere",
          "fix p faces mca/pressure " + num(PRESSURE), "compute s all mca/atom syy",
          "compute smin all reduce min c_s", "thermo_style custom step c_smin", "run 0 post no"});
  EXPECT_NEAR(equal(L, "c_smin") / before[1], 1.0, 1e-12);
  EXPECT_NEAR(before[1] / before[0], 1.0, 1e-12);
}

TEST(Pressure, ADataFileContinuesWithThePressureItsElementsCarry)
{
  // the elements carry the strain trace of their pressure in the data file (column ptrace):
  // run 0 after read_data with the fix defined again gives the stresses before write_data
  const std::string file = temp_path("pressure.data");
  double before;
  {
    Lammps L;
    pressed_slab(L, false, "", "fix p faces mca/pressure " + num(PRESSURE));
    L.cmds({"compute s all mca/atom syy", "compute smin all reduce min c_s",
            "thermo_style custom step c_smin", "run 50 post no", "write_data " + file});
    before = equal(L, "c_smin");
  }
  Lammps L;
  L.cmds({"units si", "atom_style mca", "atom_modify map array", "boundary p f p",
          "comm_modify vel yes", "read_data " + file + " fix MCA_PAIRS \"mca pairs\" \"MCA Pairs\"",
          "neighbor 1e-5 bin", "pair_style mca", "pair_coeff * * " + material_file(E, NU) + " m",
          "fix 1 all nve/sphere"});
  L.cmds(FACE_GROUPS);
  L.cmds({"fix p faces mca/pressure " + num(PRESSURE), "compute s all mca/atom syy",
          "compute smin all reduce min c_s", "thermo_style custom step c_smin", "run 0 post no"});
  EXPECT_NEAR(equal(L, "c_smin") / before, 1.0, 1e-9);
}

// The stresses of a slab whose pressure (variable ramp) rises over 40 steps and then stays, by the
// fixes of `ramp`, with the commands `hold` between the ramp and 60 more steps: the least and
// largest syy and sxx.
using Commands = std::vector<std::string>;
std::vector<double> ramp_then_hold(const Commands &ramp, const Commands &hold)
{
  Lammps L;
  pressed_slab(L, false, "",
               "variable ramp equal " + num(PRESSURE) + "*((step<40)*step/40+(step>=40))");
  L.cmds(ramp);
  L.cmds({"compute s all mca/atom syy sxx", "compute smin all reduce min c_s[1] c_s[2]",
          "compute smax all reduce max c_s[1] c_s[2]",
          "thermo_style custom step c_smin[1] c_smin[2] c_smax[1] c_smax[2]", "run 40 post no"});
  L.cmds(hold);
  L.cmd("run 60 post no");
  return {equal(L, "c_smin[1]"), equal(L, "c_smin[2]"), equal(L, "c_smax[1]"),
          equal(L, "c_smax[2]")};
}

void expect_same_stresses(const std::vector<double> &a, const std::vector<double> &b,
                          const std::string &what)
{
  for (int k = 0; k < 4; k++) EXPECT_NEAR(b[k] / a[k], 1.0, 1e-12) << what << ": value " << k;
}

TEST(Pressure, ThePressureLivesWithTheElements)
{
  // ramped by one fix and held by a new one, or split between fixes on overlapping groups: the
  // stresses of one fix throughout (a fix is a load; the elements keep what it gave them)
  const Commands one_fix = {"fix p faces mca/pressure v_ramp"};
  const std::vector<double> one = ramp_then_hold(one_fix, {});
  const std::string held = "fix hold faces mca/pressure " + num(PRESSURE);
  expect_same_stresses(one, ramp_then_hold(one_fix, {"unfix p", held}), "held by a new fix");
  expect_same_stresses(one, ramp_then_hold(one_fix, {"unfix p", held, "run 0 post no"}),
                       "held by a new fix after run 0");
  const Commands halves = {"variable half equal 0.5*v_ramp", "fix a faces mca/pressure v_half",
                           "fix b faces mca/pressure v_half"};
  expect_same_stresses(one, ramp_then_hold(halves, {}), "two fixes of half the pressure");
  const Commands overlapping = {"variable half equal 0.5*v_ramp", "fix a faces mca/pressure v_half",
                                "fix b top mca/pressure v_half",
                                "fix c bottom mca/pressure v_half"};
  expect_same_stresses(one, ramp_then_hold(overlapping, {}), "fixes on overlapping groups");
  // removed, the fix takes its share of the strain trace with it: as its pressure set to 0
  expect_same_stresses(ramp_then_hold(one_fix, {"variable ramp equal 0"}),
                       ramp_then_hold(one_fix, {"unfix p"}), "removed");
}

TEST(Pressure, OnlyCellsWithAnOpenSideAreLoaded)
{
  // the conforming plate with a hole of unittest/data (an irregular interior, fabric residuals up
  // to about 0.1), the fix on every element, nothing moved: the elements away from the outline
  // and the hole carry no stress and no force from it, the pressure all round has no net force
  Lammps L;
  L.cmds({"dimension 2",
          "units si",
          "atom_style mca",
          "atom_modify map array",
          "boundary f f p",
          "comm_modify vel yes",
          "read_data " MCA_SOURCE_DIR "/unittest/data/conforming_plate.data",
          "neighbor 6e-4 bin",
          "pair_style mca plane stress thickness 1e-3 tolerance 0.45",
          "pair_coeff * * " + material_file(E, NU) + " m",
          "fix 1 all nve/sphere disc",
          "timestep 1e-9",
          "fix p all mca/pressure " + num(PRESSURE),
          "region hole cylinder z 0 0 4.6e-3 INF INF side out units box",
          "region core block -7.5e-3 7.5e-3 -7.5e-3 7.5e-3 INF INF units box",
          "region inner intersect 2 core hole",
          "group inner region inner",
          "compute s all mca/atom sxx syy sxy",
          "variable smag atom abs(c_s[1])+abs(c_s[2])+abs(c_s[3])",
          "variable fmag atom abs(fx)+abs(fy)",
          "compute smax inner reduce max v_smag",
          "compute fmax inner reduce max v_fmag",
          "compute sall all reduce max v_smag",
          "thermo_style custom step c_smax c_fmax c_sall f_p[1] f_p[2]",
          "run 0 post no"});
  EXPECT_GE(equal(L, "count(inner)"), 50.0);
  EXPECT_EQ(equal(L, "c_smax"), 0.0);
  EXPECT_EQ(equal(L, "c_fmax"), 0.0);
  EXPECT_GT(equal(L, "c_sall"), 0.2 * PRESSURE);    // the surface elements are loaded
  // against the pressure on the outline (72 mm + the hole's 19 mm, 1 mm thick)
  const double outline_force = PRESSURE * 91e-3 * 1e-3;
  EXPECT_LT(std::fabs(equal(L, "f_p[1]")), 1e-3 * outline_force);
  EXPECT_LT(std::fabs(equal(L, "f_p[2]")), 1e-3 * outline_force);
}

namespace {

// The ring a = 5 mm, b = 10 mm of unittest/data/conforming_ring.data (scripts/conforming_packing.py
// on examples/thick_cylinder/cylinder_conforming.geo, -setnumber a 5e-3 b 10e-3 d 1e-3), plane
// strain, its bore pressed by `load` (commands on group bore, the elements within 2 d of it) and
// relaxed to rest with viscous damping critical for its breathing mode (as in.cylinder); then
// the stress intensity of the bore row (r < a + 0.75 d) against Lame's solution at the element
// centres: mean, lowest, highest
std::vector<double> pressed_ring_bore_row(const std::vector<std::string> &load)
{
  const double a = 5e-3, b = 10e-3, A = PRESSURE * a * a / (b * b - a * a), B = A * b * b;
  Lammps L;
  L.cmds({"dimension 2", "units si", "atom_style mca", "atom_modify map array", "boundary f f p",
          "comm_modify vel yes", "read_data " MCA_SOURCE_DIR "/unittest/data/conforming_ring.data",
          "neighbor 6e-4 bin", "pair_style mca plane strain tolerance 0.45",
          "pair_coeff * * " + material_file(E, NU) + " m", "fix 1 all nve/sphere disc",
          "timestep 2e-8", "variable rr atom sqrt(x*x+y*y)", "variable inbore atom v_rr<7e-3",
          "group bore variable inbore", "variable inrow atom v_rr<5.75e-3",
          "group row variable inrow", "run 0 post no"});
  L.cmds(load);
  L.cmds({"fix relax all viscous $(2*mass(all)/count(all)*sqrt(2e11/7800/(1-0.09))/7.5e-3)",
          "compute s all mca/atom sint",
          "variable ratio atom c_s/sqrt(3*" + num(B * B) + "/v_rr^4+" +
              num((1 - 2 * NU) * A * (1 - 2 * NU) * A) + ")",
          "compute rmean row reduce ave v_ratio", "compute rmin row reduce min v_ratio",
          "compute rmax row reduce max v_ratio", "thermo_style custom step c_rmean", "thermo 1000",
          "run 1000 post no"});
  return {equal(L, "c_rmean"), equal(L, "c_rmin"), equal(L, "c_rmax")};
}

}    // namespace

TEST(Pressure, ConformingRingCarriesLamesStressUpToItsBoreRow)
{
  // the thick cylinder of doc/validation_cylinder.md at its coarsest, elastic: the bore row
  // carries the exact stress intensity at its centres; the same forces by fix addforce in equal
  // shares on the row leave it well short (the pressure is missing from its averaged stress)
  const auto pressed = pressed_ring_bore_row({"fix p bore mca/pressure " + num(PRESSURE)});
  const double share = PRESSURE * 2 * M_PI * 5e-3 * 1.0;    // the bore's force per unit thickness
  const auto forced = pressed_ring_bore_row(
      {"variable share equal " + num(share) + "/count(row)", "variable fx atom v_share*x/v_rr",
       "variable fy atom v_share*y/v_rr", "fix p row addforce v_fx v_fy 0.0"});
  if (rank() == 0)
    std::printf("bore row sint / Lame: mca/pressure %.4f (%.4f .. %.4f), addforce %.4f\n",
                pressed[0], pressed[1], pressed[2], forced[0]);
  EXPECT_NEAR(pressed[0], 1.0, 0.02);
  EXPECT_NEAR(pressed[1], 1.0, 0.03);
  EXPECT_NEAR(pressed[2], 1.0, 0.03);
  EXPECT_LT(forced[0], 0.95);
}

TEST(Pressure, BadInputIsAnError)
{
  Lammps L;
  pressed_slab(L, false, "", "variable atomic atom x");
  EXPECT_LAMMPS_ERROR(L, "fix p faces mca/pressure", "Illegal fix mca/pressure command");
  EXPECT_LAMMPS_ERROR(L, "fix p faces mca/pressure 1e7 held 0",
                      "Unknown fix mca/pressure keyword: held");
  EXPECT_LAMMPS_ERROR(L, "fix p faces mca/pressure 1e7 carried 0",
                      "keyword 'carried' is obsolete: the elements carry the strain trace");
  L.cmd("fix p faces mca/pressure v_missing");
  EXPECT_LAMMPS_ERROR(L, "run 0", "Variable missing for fix mca/pressure does not exist");
  L.cmd("fix p faces mca/pressure v_atomic");
  EXPECT_LAMMPS_ERROR(L, "run 0", "Variable atomic for fix mca/pressure is not equal-style");
  // a pressure that is not a number is named as such, not as an unstable step
  L.cmds({"variable infinite equal 1e308*10", "fix p faces mca/pressure v_infinite"});
  EXPECT_LAMMPS_ERROR(L, "run 0",
                      "variable infinite is inf at step 0: the pressure must be a number");
  L.cmds({"unfix p", "pair_style zero 1e-3", "pair_coeff * *",
          "fix p faces mca/pressure " + num(PRESSURE)});
  EXPECT_LAMMPS_ERROR(L, "run 0", "Fix mca/pressure requires pair style mca");
}
