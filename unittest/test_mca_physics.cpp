// The pure functions of the formalism: splits (7)-(8), the mean-stress coefficient, objectivity
// of the stored tangential stress, the averaged stress and the material file parser.
#include "mca_material.h"
#include "mca_physics.h"
#include "mca_plasticity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace MCA;

TEST(Physics, MeanStressCoefficientIsThreeNuOverOnePlusNu)
{
  for (double nu : {0.0, 0.1, 0.25, 0.3, 0.45, 0.499}) {
    const double E = 1.0, K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu));
    EXPECT_NEAR(mean_stress_coefficient(K, G), 3 * nu / (1 + nu), 1e-12) << nu;
  }
}

TEST(Physics, NormalSplitSatisfiesBothConditionsOfEq7)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  for (int n = 0; n < 100; n++) {
    const double Gi = u(rng), Gj = u(rng), qi = u(rng), qj = u(rng), ai = u(rng), aj = u(rng);
    const double dr = u(rng) - 1.5;
    double kt, kt_swapped;
    const double ds = split_pair_increment(dr, Gi, qi, ai, Gj, qj, aj, kt);
    // recover the element strains: 2G e + a dm = ds on each side; they must add up to dr
    const double ei = (ds - ai) / (2 * Gi), ej = (ds - aj) / (2 * Gj);
    EXPECT_NEAR(ei * qi + ej * qj, dr, 1e-12);
    EXPECT_NEAR(ds, split_pair_increment(dr, Gj, qj, aj, Gi, qi, ai, kt_swapped), 1e-12);    // i <-> j
    EXPECT_DOUBLE_EQ(kt, kt_swapped);
  }
}

TEST(Physics, ShearSplitSatisfiesEq8)
{
  const double Gi = 2.0, Gj = 0.5, qi = 0.7, qj = 1.3, dut = 1e-3;
  double kt;
  split_pair_increment(0.0, Gi, qi, 0.0, Gj, qj, 0.0, kt);
  const double dtau = kt * dut;
  const double gi = dtau / (2 * Gi), gj = dtau / (2 * Gj);
  EXPECT_NEAR(gi * qi + gj * qj, dut, 1e-15);
}

TEST(Physics, EqualElementsReduceToPrototype)
{
  // equal material and size: d sigma = G dr / q + a dm_mean, d tau = G du / q
  const double G = 3.0, q = 0.5, a = 0.4;
  double kt;
  EXPECT_DOUBLE_EQ(split_pair_increment(1e-3, G, q, a * 2.0, G, q, a * 2.0, kt), G * 1e-3 / q + a * 2.0);
  EXPECT_DOUBLE_EQ(kt, G / q);
}

TEST(Physics, SurfaceDistanceIsRadicalPlane)
{
  EXPECT_DOUBLE_EQ(surface_distance(2.0, 1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(surface_distance(3.0, 1.0, 2.0), 1.0);    // touching: q = R
  EXPECT_DOUBLE_EQ(surface_distance(3.3, 1.0, 2.0) + surface_distance(3.3, 2.0, 1.0), 3.3);
}

TEST(Physics, RotateWithPairIsARotation)
{
  // a pair turning by a per-step angle: the in-plane tangential part turns with it, the
  // out-of-plane part stays, to third order in the angle
  const double a[3] = {1, 0, 0};
  const double angle = 0.01, c = std::cos(angle), s = std::sin(angle);
  const double b[3] = {c, s, 0};
  double v[3] = {0, 2, 1};
  rotate_with_pair(a, b, 0.0, v);
  EXPECT_NEAR(v[0], -2 * s, 1e-8);
  EXPECT_NEAR(v[1], 2 * c, 1e-8);
  EXPECT_NEAR(v[2], 1, 1e-8);
  EXPECT_NEAR(dot3(v, b), 0.0, 1e-15);
  // spin about the pair axis
  const double psi = 1e-3;
  double w[3] = {0, 1, 0};
  rotate_with_pair(a, a, psi, w);
  EXPECT_NEAR(w[1], std::cos(psi), 1e-9);
  EXPECT_NEAR(w[2], std::sin(psi), 1e-9);
}

TEST(Physics, SurfaceAreaFactorIsExactForCubicFaces)
{
  const double u[3] = {0, 0, 1};    // outward normal of a (001) face
  // fcc: 4 bonds in the face plane and 4 below, weight qS/V = 1/4 each
  std::vector<double> n, w;
  const double h = 1 / std::sqrt(2.0);
  for (const auto &v : std::vector<std::array<double, 3>>{{h, h, 0}, {h, -h, 0}, {-h, h, 0}, {-h, -h, 0},
                                                          {h, 0, -h}, {-h, 0, -h}, {0, h, -h}, {0, -h, -h}}) {
    n.insert(n.end(), v.begin(), v.end());
    w.push_back(0.25);
  }
  EXPECT_NEAR(surface_area_factor(8, w.data(), n.data(), u), 1.5, 1e-14);
  // sc: 4 bonds in the face plane and 1 below, weight 1/2 each: nothing is missing in-plane
  n = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, -1};
  w = {0.5, 0.5, 0.5, 0.5, 0.5};
  EXPECT_NEAR(surface_area_factor(5, w.data(), n.data(), u), 1.0, 1e-14);
}

TEST(Physics, StressIntensityOfUniaxialAndShear)
{
  const double uni[6] = {5, 0, 0, 0, 0, 0}, shear[6] = {0, 0, 0, 1, 0, 0};
  EXPECT_DOUBLE_EQ(stress_intensity(uni), 5.0);
  EXPECT_DOUBLE_EQ(stress_intensity(shear), std::sqrt(3.0));
}

TEST(Physics, AveragedStressOfFccShellIsIsotropic)
{
  // (1/V) sum q S n n over the 12 fcc neighbours with V = d^3/sqrt2, S = d^2/(2 sqrt2), q = d/2
  const double d = 1.0, V = d * d * d / std::sqrt(2.0), S = d * d / (2 * std::sqrt(2.0));
  double s6[6] = {0, 0, 0, 0, 0, 0};
  const double zero[3] = {0, 0, 0};
  const int nb[12][3] = {{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, 0, 1}, {1, 0, -1},
                         {-1, 0, 1}, {-1, 0, -1}, {0, 1, 1}, {0, 1, -1}, {0, -1, 1}, {0, -1, -1}};
  for (const auto &v : nb) {
    const double n[3] = {v[0] / std::sqrt(2.0), v[1] / std::sqrt(2.0), v[2] / std::sqrt(2.0)};
    double t6[6];
    pair_stress_tensor(S, n, 1.0, zero, t6);
    for (int k = 0; k < 6; k++) s6[k] += 0.5 * d / V * t6[k];
  }
  for (int k = 0; k < 3; k++) EXPECT_NEAR(s6[k], 1.0, 1e-14);
  for (int k = 3; k < 6; k++) EXPECT_NEAR(s6[k], 0.0, 1e-14);
}

struct RejectedCase {
  const char *text, *message;
};

template <size_t N> void expect_rejected(const RejectedCase (&cases)[N])
{
  for (const auto &c : cases) {
    try {
      parse_materials(c.text);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (MaterialError &e) {
      EXPECT_THAT(e.what(), ::testing::ContainsRegex(c.message)) << c.text;
    }
  }
}

TEST(Materials, ParsesBothElasticForms)
{
  const auto lib = parse_materials("# UNITS: si\nmaterial a\n density 2\n E 3\n nu 0.25\n"
                                   "material b # second\n density 1\n K 2\n G 1\n"
                                   "interface a b\n bonded no\n");
  ASSERT_EQ(lib.materials.size(), 2u);
  EXPECT_DOUBLE_EQ(lib.find("a")->E(), 3.0);
  EXPECT_NEAR(lib.find("a")->nu(), 0.25, 1e-15);
  EXPECT_DOUBLE_EQ(lib.find("b")->K, 2.0);
  ASSERT_NE(lib.find_interface("b", "a"), nullptr);
  EXPECT_FALSE(lib.find_interface("b", "a")->bonded);
}

TEST(Materials, BadInputIsRejectedWithTheLine)
{
  const RejectedCase cases[] = {
      {"material a\n density 1\n E 1\n", "line 1: material a: give the elastic constants"},
      {"material a\n density 1\n E 1\n nu 0.5\n", "nu must be in \\(-1, 0.5\\)"},
      {"material a\n density 1\n E -1\n nu 0.3\n", "E must be > 0"},
      {"material a\n density 1\n K 1\n G -1\n", "K and G must be > 0"},
      {"material a\n E 1\n nu 0.3\n", "density must be given and > 0"},
      {"material a\n density 1\n E 1\n nu 0.3\n K 2\n", "either 'E' and 'nu' or 'K' and 'G'"},
      {"material a\n density x\n", "line 2: expected a number for 'density', got 'x'"},
      {"material a\n colour 1\n", "line 2: unknown material keyword 'colour'"},
      {"density 1\n", "line 1: 'density' outside a material or interface block"},
      {"material a\n density 1\n E 1\n nu 0.3\ninterface a b\n", "interface names unknown material b"},
      {"# nothing\n", "no material defined"},
  };
  expect_rejected(cases);
}

TEST(Plasticity, HardeningLaws)
{
  Hardening h;
  h.yield0 = 100;
  EXPECT_DOUBLE_EQ(h.yield_stress(0.3), 100);    // perfectly plastic
  h.law = Hardening::LINEAR;
  h.modulus = 50;
  EXPECT_DOUBLE_EQ(h.yield_stress(0.2), 110);
  h.law = Hardening::LUDWIK;
  h.strength = 200;
  h.exponent = 0.5;
  EXPECT_DOUBLE_EQ(h.yield_stress(0.04), 140);
  EXPECT_DOUBLE_EQ(h.slope(0.04), 200 * 0.5 / 0.2);
  parse_hardening_table("# eps sigma\n0 100\n0.1 150\n0.3 170\n", h);
  EXPECT_DOUBLE_EQ(h.yield_stress(0.05), 125);
  EXPECT_DOUBLE_EQ(h.yield_stress(0.2), 160);
  EXPECT_DOUBLE_EQ(h.yield_stress(1.0), 170);    // constant past the end
  EXPECT_DOUBLE_EQ(h.slope(0.05), 500);
}

TEST(Plasticity, RadialReturnLandsOnTheHardenedYieldSurface)
{
  const double G = 1000;
  Hardening lin;
  lin.law = Hardening::LINEAR;
  lin.yield0 = 100;
  lin.modulus = 300;
  // elastic: no change
  auto r = radial_return(90, G, 0.0, lin);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_EQ(r.depl, 0.0);
  // linear hardening: closed form x = (s - s0)/(3G + H)
  r = radial_return(200, G, 0.0, lin);
  EXPECT_NEAR(r.depl, 100.0 / 3300.0, 1e-15);
  EXPECT_NEAR(r.scale * 200, lin.yield_stress(r.depl), 1e-10);
  // nonlinear law: the consistency condition s - 3G x = sigma_y(epl + x) holds
  Hardening lud;
  lud.law = Hardening::LUDWIK;
  lud.yield0 = 100;
  lud.strength = 400;
  lud.exponent = 0.3;
  r = radial_return(250, G, 0.01, lud);
  EXPECT_NEAR(250 - 3 * G * r.depl, lud.yield_stress(0.01 + r.depl), 1e-9);
  EXPECT_NEAR(r.scale * 250, lud.yield_stress(0.01 + r.depl), 1e-9);
}

TEST(Plasticity, PairCorrectionScalesTheDeviatorAboutTheMean)
{
  double sigma = 300, tau[3] = {10, -20, 0};
  correct_pair_stress(0.5, 1.0, 100, sigma, tau);
  EXPECT_DOUBLE_EQ(sigma, 200);
  EXPECT_DOUBLE_EQ(tau[0], 5);
  EXPECT_DOUBLE_EQ(tau[1], -10);
}

TEST(Plasticity, PlaneStressReturnKeepsSzzZeroOnTheYieldSurface)
{
  const double E = 1000, nu = 0.3, G = E / (2 * (1 + nu));
  Hardening h;
  h.law = Hardening::LINEAR;
  h.yield0 = 1;
  h.modulus = 20;
  // pure shear: no in-plane mean, the return is radial and depl = (sint - sy)/(3G + H)
  auto r = plane_stress_return(0, 0, 2.0 / std::sqrt(3.0), G, E, nu, 0.0, h);
  EXPECT_NEAR(r.depl, (2.0 - 1.0) / (3 * G + 20), 1e-12);
  EXPECT_NEAR(r.beta * 2.0, h.yield_stress(r.depl), 1e-10);
  // uniaxial stress trial 3 (yield 1): the returned state is on the hardened surface
  r = plane_stress_return(3, 0, 0, G, E, nu, 0.0, h);
  const double hm = 1.5, dev = 1.5;    // (sxx+syy)/2 and (sxx-syy)/2 of the trial
  const double sxx = r.beta * dev + r.alpha * hm, syy = -r.beta * dev + r.alpha * hm;
  const double sint = std::sqrt(sxx * sxx - sxx * syy + syy * syy);    // von Mises, szz = 0
  EXPECT_NEAR(sint, h.yield_stress(r.depl), 1e-9);
  EXPECT_LT(r.beta, r.alpha);    // the mean relaxes less than the deviator
}

TEST(Materials, PlasticKeywordsAndTheirErrors)
{
  const auto lib = parse_materials("material a\n density 1\n E 1e9\n nu 0.3\n yield 1e6\n hardening ludwik 2e6 0.4\n");
  EXPECT_TRUE(lib.find("a")->plastic());
  EXPECT_EQ(lib.find("a")->plasticity.law, Hardening::LUDWIK);
  const RejectedCase cases[] = {
      {"material a\n density 1\n E 1 \n nu 0.3\n yield 0\n", "yield stress must be > 0"},
      {"material a\n density 1\n E 1 \n nu 0.3\n yield -5\n", "yield stress must be > 0"},
      {"material a\n density 1\n E 1 \n nu 0.3\n hardening linear 5\n", "hardening needs a 'yield' stress"},
      {"material a\n density 1\n E 1 \n nu 0.3\n yield 1\n hardening linear -5\n", "hardening modulus must be >= 0"},
      {"material a\n density 1\n E 1 \n nu 0.3\n yield 1\n hardening swift 1 2\n", "unknown hardening law 'swift'"},
      {"material a\n density 1\n E 1 \n nu 0.3\n hardening table /nonexistent.tab\n", "cannot open hardening table /nonexistent.tab"},
  };
  expect_rejected(cases);
  Hardening h;
  for (const char *bad : {"0 100\n0.2 150\n0.1 160\n", "0 100\n0.1 90\n", "0.1 100\n0.2 120\n", "0 100\n"}) {
    EXPECT_THROW(parse_hardening_table(bad, h), MaterialError) << bad;
  }
  try {
    parse_hardening_table("0 100\n0.2 150\n0.1 160\n", h);
  } catch (MaterialError &e) {
    EXPECT_THAT(e.what(), ::testing::ContainsRegex("not monotonic"));
  }
}

int main(int argc, char **argv)
{
  ::testing::InitGoogleMock(&argc, argv);
  return RUN_ALL_TESTS();
}
