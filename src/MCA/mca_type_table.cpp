/* ----------------------------------------------------------------------
   MCA package for LAMMPS. Copyright (c) 2026 the MCA for LAMMPS developers.
   SPDX-License-Identifier: GPL-2.0-only (see LICENSE)
------------------------------------------------------------------------- */

#include "mca_type_table.h"

#include "mca_physics.h"

using namespace MCA;

// friction of two materials without an interface that gives one: the material's own for like
// materials or where only one has a law; the smaller mu of two Coulomb laws
static bool mixed_friction(const Material &mi, const Material &mj, FrictionLaw &fr)
{
  if (&mi == &mj || mj.friction.kind == FrictionLaw::NONE)
    fr = mi.friction;
  else if (mi.friction.kind == FrictionLaw::NONE)
    fr = mj.friction;
  else if (mi.friction.kind == FrictionLaw::COULOMB && mj.friction.kind == FrictionLaw::COULOMB)
    fr = mi.friction.mu <= mj.friction.mu ? mi.friction : mj.friction;
  else
    return false;
  return true;
}

TypeTable MCA::build_type_table(MaterialLibrary library, const std::vector<std::string> &names,
                                int dimension, Plane plane, const std::string &file)
{
  TypeTable t;
  const int ntypes = (int) names.size() - 1;
  const int n = ntypes + 1;
  t.ntypes = ntypes;
  t.library = std::move(library);
  t.material.assign(n, -1);
  for (auto *v : {&t.G, &t.K, &t.a, &t.rho, &t.pmod, &t.E, &t.nu, &t.Kmean, &t.lambda_zz,
                  &t.lambda_in_plane, &t.surface_nu})
    v->assign(n, 0.0);
  const bool planar = dimension == 2;
  for (int type = 1; type <= ntypes; type++) {
    if (names[type] == "NULL") continue;
    const Material *m = t.library.find(names[type]);
    if (!m)
      throw MaterialError("Material " + names[type] + " for atom type " + std::to_string(type) +
                          " is not in material file " + file);
    t.material[type] = (int) (m - t.library.materials.data());
    t.G[type] = m->G;
    t.K[type] = m->K;
    t.a[type] = mean_stress_coefficient(m->K, m->G);
    t.rho[type] = m->density;
    t.pmod[type] = m->p_modulus();
    t.E[type] = m->E();
    t.nu[type] = m->nu();
    // 2d: the mean stress includes szz; plane strain keeps ezz = 0 (szz grows by lambda tr),
    // plane stress keeps szz = 0 (ezz = -lambda/(lambda + 2G) tr). The coefficient a of (6)
    // is the same in both (doc/formalism.md).
    const double lambda = m->K - 2.0 * m->G / 3.0;
    t.Kmean[type] = (planar && plane == PLANE_STRESS) ? m->K * 2.0 * m->G / (lambda + 2.0 * m->G)
                                                      : m->K;
    t.lambda_zz[type] = (planar && plane == PLANE_STRAIN) ? lambda : 0.0;
    const double G = t.G[type], lambda_of_K = t.K[type] - 2.0 * G / 3.0;
    t.lambda_in_plane[type] = (planar && plane == PLANE_STRESS)
        ? 2.0 * G * lambda_of_K / (lambda_of_K + 2.0 * G)
        : lambda_of_K;
    const double nu = t.nu[type];
    t.surface_nu[type] = planar && plane == PLANE_STRAIN ? nu / (1.0 - nu) : nu;
    if (m->plastic()) t.any_plastic = true;
  }

  t.moduli_alike = true;
  t.every_type_interacts = true;
  for (int type = 1, first = 0; type <= ntypes; type++) {
    if (t.material[type] < 0) {
      t.every_type_interacts = false;
      continue;
    }
    if (!first) first = type;
    t.moduli_alike = t.moduli_alike && t.G[type] == t.G[first] && t.a[type] == t.a[first] &&
        t.pmod[type] == t.pmod[first];
  }

  t.bondable.assign((size_t) n * n, 0);
  t.side_criterion.assign((size_t) n * n, FractureCriterion{});
  t.friction.assign((size_t) n * n, FrictionLaw{});
  t.forming.assign((size_t) n * n, BondForming{});
  int count = 0;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      if (!t.interacting(i, j)) continue;
      const Material &mi = t.library.materials[t.material[i]];
      const Material &mj = t.library.materials[t.material[j]];
      const Interface *f = t.library.find_interface(mi.name, mj.name);
      const int ij = t.index(i, j), ji = t.index(j, i);
      t.bondable[ij] = t.bondable[ji] = f ? f->bonded : 1;
      // strength: the interface's on both sides, else each side its own material's (11)
      const bool f_fracture = f && f->fracture.kind != FractureCriterion::NONE;
      t.side_criterion[ij] = f_fracture ? f->fracture : mi.fracture;
      t.side_criterion[ji] = f_fracture ? f->fracture : mj.fracture;
      FrictionLaw fr;
      if (f && f->friction.kind != FrictionLaw::NONE)
        fr = f->friction;
      else if (!mixed_friction(mi, mj, fr))
        throw MaterialError("Materials " + mi.name + " and " + mj.name +
                            " have different friction laws: give their interface a friction "
                            "line in " +
                            file);
      // welding: the interface's, else a material's with itself; unlike materials do not weld
      BondForming bf;
      if (f && f->forming.given)
        bf = f->forming;
      else if (&mi == &mj)
        bf = mi.forming;
      t.friction[ij] = t.friction[ji] = fr;
      t.forming[ij] = t.forming[ji] = bf;
      if (t.side_criterion[ij].kind != FractureCriterion::NONE ||
          t.side_criterion[ji].kind != FractureCriterion::NONE)
        t.any_fracture = true;
      if (t.side_criterion[ij].energy > 0.0 || t.side_criterion[ji].energy > 0.0)
        t.any_softening = true;
      if (fr.kind != FrictionLaw::NONE || bf.enabled || !t.bondable[ij]) t.unbonded_physics = true;
      if (bf.enabled) t.any_forming = true;
      if (fr.has_state()) t.any_friction_state = true;
      count++;
    }
  if (count == 0)
    throw MaterialError("Incorrect args for pair_style mca coefficients: all types NULL");
  return t;
}
