#!/usr/bin/python3
"""The surface layers of validation/in.surface_bar's bars and strips, affine and relaxed:
writes doc/validation_surfaces.md from the runs of scripts/validate-surfaces.sh.

    surface_bar.py RUNS_DIR > doc/validation_surfaces.md

RUNS_DIR holds runs.txt (one line per run: TAG DIM KIND CPU_SECONDS, KIND lattice or conforming,
its seed after a colon) and each run's TAG_affine.dump and TAG_relaxed.dump (id x y z sxx cxx).
The side faces are where the extreme element centres lie (the surface layers' centres); an
element's depth is its distance from the nearest side face. Rows by depth, in d: the surface
layer below 0.3, the second layer 0.3 .. 1.2, the third 1.2 .. 2.1 (fcc (100) planes lie 0.71 d
apart, hexagonal rows 0.87 d, the conforming layers about 0.85 d); in 3d only elements 2.5 d or
more from the other side face, and the edges (below 0.3 d from two faces) apart. Only the
middle third of the length counts (the grips 16 d away), and the core is the elements 3 d or
more from every side face there."""
import math
import os
import sys
import numpy as np

D = 1e-3
S = 1.0e8
TOLERANCE = 0.005
ROWS = (("surface layer", 0.0, 0.3), ("second layer", 0.3, 1.2), ("third layer", 1.2, 2.1))


def load(path):
    data = np.loadtxt(path, skiprows=9)
    return data[:, 1:4] / D, data[:, 4] / S, data[:, 5] / S


def affine_forces(path):
    """|force| / (S d^2) of each element in the affine field (the grips' included)"""
    data = np.loadtxt(path, skiprows=9)
    return np.linalg.norm(data[:, 6:9], axis=1) / (S * D * D)


def groups(xyz, dim):
    """The element sets of the rows, the edges and the core (boolean masks)."""
    x = xyz[:, 0]
    middle = np.abs(x - 0.5 * (x.min() + x.max())) < (x.max() - x.min()) / 6
    axes = (1,) if dim == 2 else (1, 2)
    depth = np.stack([np.minimum(xyz[:, k] - xyz[:, k].min(), xyz[:, k].max() - xyz[:, k])
                      for k in axes], axis=1)
    nearest, other = depth.min(axis=1), depth.max(axis=1)
    away = other >= 2.5 if dim == 3 else np.ones(len(x), dtype=bool)
    sets = {name: middle & away & (nearest >= lo) & (nearest < hi) for name, lo, hi in ROWS}
    if dim == 3:
        sets["edges"] = middle & (other < 0.3)
    sets["core"] = middle & (nearest >= 3.0)
    return sets


def measure(runs_dir, tag, dim):
    """Per set: count, the affine and relaxed mean sxx / S, the relaxed mean against the core's
    and its standard error; raw (the averaged stress (4)) and fabric-corrected (cxx)."""
    xyz, affine, affine_c = load(os.path.join(runs_dir, f"{tag}_affine.dump"))
    _, relaxed, relaxed_c = load(os.path.join(runs_dir, f"{tag}_relaxed.dump"))
    sets = groups(xyz, dim)
    force = affine_forces(os.path.join(runs_dir, f"{tag}_affine.dump"))
    out = {"force": {name: float(np.sqrt((force[m] ** 2).mean())) for name, m in sets.items()}}
    for kind, (a, r) in (("raw", (affine, relaxed)), ("corrected", (affine_c, relaxed_c))):
        core = r[sets["core"]].mean()
        out[kind] = {name: (int(m.sum()), a[m].mean(), r[m].mean(), r[m].mean() / core,
                            r[m].std() / core / math.sqrt(max(m.sum(), 1)))
                     for name, m in sets.items()}
    return out


def pct(value, digits=1):
    return f"{100 * (value - 1):+.{digits}f}%"


def main(runs_dir):
    runs = []
    for line in open(os.path.join(runs_dir, "runs.txt")):
        tag, dim, kind, cpu = line.split()
        runs.append((tag, int(dim), kind, float(cpu), measure(runs_dir, tag, int(dim))))

    def label(dim, kind):
        body = "3d bar, " if dim == 3 else "2d strip, "
        if kind == "lattice":
            return body + ("fcc lattice, (100) faces" if dim == 3 else "hexagonal lattice, rows along x")
        balanced = ", surface_balance yes" if kind.endswith(":balanced") else ""
        if kind.startswith("conforming:cube"):
            return "3d cube of 8 d, unittest/data/conforming_cube.data" + balanced
        return body + f"conforming_packing.py (gmsh seed {kind.split(':')[1]}){balanced}"

    def conforming_mean(dim, kind, name, balanced=False):
        values = [m[kind][name][3] for _, di, k, _, m in runs
                  if di == dim and k != "lattice" and not k.startswith("conforming:cube")
                  and k.endswith(":balanced") == balanced]
        return float(np.mean(values)), (float(np.std(values)) if len(values) > 1 else 0.0), len(values)

    print("# Validation: the surface layers of a packing in uniaxial stress, relaxed")
    print()
    print("Written by `scripts/validate-surfaces.sh` (validation/in.surface_bar, "
          "validation/surface_bar.py) from the runs it made.")
    print()
    print("A bar of length 48 d and section 12 d x 12 d (2d: a strip of 48 d x 12 d in plane "
          "stress), elastic steel (E = 200 GPa, nu = 0.3), elements of size d = 1 mm, held at "
          "both ends by frictionless grips (the end elements keep their x and move freely "
          "across). The uniaxial stress S along x is imposed on the element centres (the affine "
          "field of Hooke's law: the affine columns, as the unit tests of the conforming "
          "packings read it) and the bar is then relaxed with viscous damping critical for its "
          "first extensional mode, for 8000 steps (11 periods of that mode; four times as many give "
          "the same stresses to four digits), "
          "until every element is in balance. The exact state is the uniform stress S, so the "
          "layers under the side faces should carry what the core carries. Packings: the "
          "lattices, whose faces the free-surface treatment of pair_style mca makes exact, and "
          "those of `scripts/conforming_packing.py` from validation/surface_bar.geo and "
          "surface_strip.geo (the body inset by half a layer, as [howto_packing.md]"
          "(howto_packing.md) says; the tolerance and skin the tool prints), three of each "
          "(gmsh's random seed: `Mesh.RandomSeed`). Elastic and measured in d, the problem is "
          "the same at every element size: what a layer carries against the core does not "
          "change with d, and in a body of a given size the layers' share of the section falls "
          "as d.")
    print()
    print("Rows by the depth of the element centres below the nearest side face: " +
          ", ".join(f"the {name} {lo:g} .. {hi:g} d" for name, lo, hi in ROWS) +
          "; in 3d the face rows 2.5 d or more from the other side face, and the edges (within "
          "0.3 d of two faces) apart. The middle third of the length only; the core: 3 d or "
          "more from every side face. Each row's mean sxx of the relaxed bar against the "
          "core's (+- its standard error, from the scatter of the elements), for the averaged "
          "stress (4) and for the stress corrected for each cell's fabric (compute mca/atom "
          "cxx, [compute_mca_atom.md](compute_mca_atom.md)).")
    print()
    for kind, title in (("raw", "Averaged stress (4), sxx / S"), ("corrected", "Corrected for the fabric (cxx), sxx / S")):
        print(f"## {title}")
        print()
        head = "| packing | elements | CPU (s) | core, affine / relaxed |"
        rule = "|---|---|---|---|"
        for name, _, _ in ROWS:
            head += f" {name}: affine | relaxed / core |"
            rule += "---|---|"
        head += " edges: affine | relaxed / core |"
        rule += "---|---|"
        print(head)
        print(rule)
        for tag, dim, k, cpu, m in runs:
            v = m[kind]
            count = sum(1 for _ in open(os.path.join(runs_dir, f"{tag}_affine.dump"))) - 9
            row = f"| {label(dim, k)} | {count} | {cpu:.0f} | {v['core'][1]:.4f} / {v['core'][2]:.4f} |"
            for name, _, _ in ROWS:
                _, a, _, rc, se = v[name]
                row += f" {a:.4f} | {rc:.4f} +- {se:.4f} |"
            if "edges" in v:
                _, a, _, rc, se = v["edges"]
                row += f" {a:.4f} | {rc:.4f} +- {se:.4f} |"
            else:
                row += " - | - |"
            print(row)
        print()
    surface = ROWS[0][0]
    m3, s3, n3 = conforming_mean(3, "raw", surface)
    m2, s2, n2 = conforming_mean(2, "raw", surface)
    c3 = conforming_mean(3, "corrected", surface)[0]
    c2 = conforming_mean(2, "corrected", surface)[0]
    lattice = {dim: m["raw"][surface][3] for _, dim, k, _, m in runs if k == "lattice"}
    # as good as the 2d layers: within 0.5% of the core, for the averaged stress and corrected
    good = all(abs(v - 1) <= TOLERANCE for v in (m3, c3))
    print("## Why: the surface elements are out of balance in the affine field")
    print()
    print("The rms force on an element in the affine field, over S d^2 (the interior of an "
          "irregular cell is in balance in a uniform stress, since its faces close: the sum of "
          "S n over them is zero; a surface cell's bonded faces leave an open side whose area "
          "vector must be normal to the surface for the in-plane stress to balance on it). "
          "Where the surface elements are out of balance, the relaxation moves them off the "
          "affine field and the layer carries less.")
    print()
    names = [name for name, _, _ in ROWS] + ["core"]
    print("| packing | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for tag, dim, k, cpu, m in runs:
        print(f"| {label(dim, k)} | " + " | ".join(f"{m['force'][name]:.4f}" for name in names) + " |")
    print()
    print("## Findings")
    print()
    print(f"- The lattices: the surface layer carries {', '.join(f'{pct(v, 2)} ({dim}d)' for dim, v in sorted(lattice.items()))} "
          "against the core once relaxed: their faces are exact, and the grips hold the bar in "
          "uniaxial stress.")
    print(f"- Conforming packings, the surface layer once relaxed, mean over the packings "
          f"(standard deviation): 3d {pct(m3)} ({100 * s3:.1f}%) of {n3}, 2d {pct(m2)} "
          f"({100 * s2:.1f}%) of {n2}; corrected for the fabric 3d {pct(c3)}, 2d {pct(c2)}.")
    mb, sb, nb = conforming_mean(3, "raw", surface, True)
    cb = conforming_mean(3, "corrected", surface, True)[0]
    good_balanced = all(abs(v - 1) <= TOLERANCE for v in (mb, cb))
    cubes = {k: m for _, _, k, _, m in runs if k.startswith("conforming:cube")}

    def cube_relaxed(kind):
        """the relaxed cube's surface layer and edges against S, raw (corrected)"""
        raw, cor = cubes[kind]["raw"], cubes[kind]["corrected"]
        return (f"its surface layer carries {raw[surface][2]:.4f} of S (corrected {cor[surface][2]:.4f}), "
                f"its edges {raw['edges'][2]:.4f} ({cor['edges'][2]:.4f})")

    if "conforming:cube" in cubes:
        raw = cubes["conforming:cube"]["raw"]
        print(f"- The 8 mm cube of the unit tests (8 elements across; its core is a few elements, "
              f"so against S): once relaxed {cube_relaxed('conforming:cube')}; "
              f"in the imposed field, which unittest "
              f"ElasticSurfaces.ConformingTetrahedralPackingFillsItsBodyAndCarriesUniaxialStress "
              f"reads (its face layers within 0.5% of S there), {raw[surface][1]:.4f} and "
              f"{raw['edges'][1]:.4f}. On so small a body every face element is within 3.5 d of an "
              f"edge.")
    if nb:
        print(f"- With `pair_style mca surface_balance yes` (3d face cells balanced in a uniform "
              f"stress along the surface: [pair_style mca](pair_style_mca.md), \"Free surfaces\"), "
              f"the 3d surface layer once relaxed: {pct(mb)} ({100 * sb:.1f}%) of {nb}, corrected "
              f"{pct(cb)}; the rms force in the affine field falls to "
              + ", ".join(f"{m['force'][surface]:.3f}" for _, di, k, _, m in runs
                          if di == 3 and k.endswith(":balanced") and not k.startswith("conforming:cube"))
              + " S d^2.")
        if "conforming:cube:balanced" in cubes:
            balanced = cubes["conforming:cube:balanced"]["raw"]
            print(f"  The cube with it: relaxed, {cube_relaxed('conforming:cube:balanced')}; in the "
                  f"imposed field its surface layer reads {balanced[surface][1]:.4f} (default "
                  f"{cubes['conforming:cube']['raw'][surface][1]:.4f}). Near edges the "
                  f"balance moves the reading of an imposed field, and the cube's face layers "
                  f"would leave the 0.5% of unittest "
                  f"ElasticSurfaces.ConformingTetrahedralPackingFillsItsBodyAndCarriesUniaxialStress "
                  f"with it: not yet the default "
                  f"(ElasticSurfaces.BalancedFaceCellsCarryTheImposedStressInBalance compares the "
                  f"two).")
    print(f"- Against issue 32's \"3d conforming packings whose surface layers are as good as "
          f"the 2d ones\", read here as the 3d surface layer within {100 * TOLERANCE:g}% of the "
          f"core once relaxed, for the averaged stress and for the corrected one (the 2d layers "
          f"are within 0.1%): {'PASS' if good else 'FAIL'} by default"
          + (f", {'PASS' if good_balanced else 'FAIL'} with surface_balance yes" if nb else "") + ".")
    print()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
