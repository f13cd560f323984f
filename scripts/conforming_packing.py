#!/usr/bin/python3
"""A packing whose surface layer follows the boundary of a body, for atom_style mca.

    conforming_packing.py BODY.geo OUT.data SIZE [-setnumber NAME VALUE ...]

gmsh meshes BODY.geo (2d: its surfaces, 3d: its volumes) with triangles or tetrahedra of size
SIZE (the mesher BODY.geo chooses: Mesh.Algorithm = 6, frontal-Delaunay, gives the most regular
triangles). Its nodes on the boundary become the surface layer of elements: they lie on the
boundary, so a hole is round and a notch has its radius. Since pair_style mca closes a surface
element's cell half a layer beyond its centre, BODY.geo describes the surface of the element
centres: the body inset by h/2, h the layer spacing (sqrt(3)/2 SIZE for triangles of side SIZE).
The -setnumber pairs go to gmsh (its DefineConstant parameters).

In 2d the layer under the surface is made regular: one element above the middle of every
boundary segment, at the apex of the equilateral triangle on it (a surface layer whose elements
lean on irregular partners is softer than the body). The elements of
those two layers and of curves inside the body (which BODY.geo may use to mark lines of
elements, as the grips of examples/notched_bar) stay where they are; the mesh nodes further
inside are relaxed by repulsive springs between Delaunay neighbours (rest length 1.2 SIZE, as
Persson and Strang's distmesh), which fills the layer's band and evens the spacing. In 3d the
boundary nodes stay; the layer under them starts at the apexes of the regular tetrahedra on every
other boundary face (as a close packing stacks its layers), the interior is an fcc lattice of
nearest-neighbour distance SIZE (gmsh's own interior nodes lie about 1.4 SIZE apart, much sparser
than its surface), and the same springs, between all pairs closer than their rest length, relax
both. Diameters are the mean lengths of the final Delaunay triangulation's edges at each element.

Writes OUT.data in the data-file format of atom_style mca (type 1, volume 0: the pair style makes
the cells and bonds at the first run; any mass: it sets density times cell volume), and prints
the tolerance that bonds every edge of the triangulation (pair_style mca tolerance) and the
neighbor skin that tolerance needs. Needs Debian's gmsh, python3-numpy, python3-scipy and
python3-matplotlib (gmsh and scipy installed with apt-get when missing)."""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import numpy as np

# gmsh 2.2 element types: 2-node line, 3-node triangle, 4-node tetrahedron
LINE, TRIANGLE, TETRAHEDRON = 1, 2, 4
RELAX_STEPS = 300


def install_missing_packages():
    """Installs Debian's gmsh and python3-scipy when they are missing, as the repository's scripts
    install what they need (numpy and matplotlib come with scripts/lammps.sh)."""
    missing = [] if shutil.which("gmsh") else ["gmsh"]
    try:
        import scipy.spatial  # noqa: F401
    except ImportError:
        missing.append("python3-scipy")
    if not missing:
        return
    print(f"conforming_packing: installing {' '.join(missing)} (apt-get)", file=sys.stderr)
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for cmd in (["apt-get", "update", "-qq"], ["apt-get", "install", "-y", "-qq"] + missing):
        if subprocess.run(sudo + cmd, env=env, stdout=subprocess.DEVNULL).returncode != 0:
            sys.exit(f"conforming_packing: apt-get could not install {' '.join(missing)} "
                     f"(Debian: apt-get install {' '.join(missing)})")


def mesh(geo, size, setnumbers):
    with tempfile.TemporaryDirectory() as tmp:
        msh = os.path.join(tmp, "body.msh")
        # -3 meshes the volumes if there are any, else the surfaces
        cmd = ["gmsh", geo, "-3", "-format", "msh22", "-o", msh, "-clmin", repr(0.999 * size),
               "-clmax", repr(size), "-v", "2"] + setnumbers
        try:
            done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        except FileNotFoundError:
            sys.exit("conforming_packing: gmsh is not installed (Debian: apt-get install gmsh)")
        if done.returncode != 0 or not os.path.exists(msh):
            sys.exit(f"conforming_packing: gmsh failed on {geo}:\n{done.stdout}")
        return read_msh(msh)


def read_msh(path):
    """Node coordinates (N x 3), the cells (triangles, tetrahedra) and the nodes of the mesh's
    line elements (its curves)."""
    lines = open(path).read().split("\n")
    start = lines.index("$Nodes") + 2
    count = int(lines[start - 1])
    ids, xyz = [], []
    for line in lines[start:start + count]:
        v = line.split()
        ids.append(int(v[0]))
        xyz.append([float(t) for t in v[1:4]])
    index = {node: k for k, node in enumerate(ids)}
    start = lines.index("$Elements") + 2
    cells = {LINE: [], TRIANGLE: [], TETRAHEDRON: []}
    for line in lines[start:start + int(lines[start - 1])]:
        v = [int(t) for t in line.split()]
        if v[1] in cells:
            cells[v[1]].append([index[n] for n in v[3 + v[2]:]])
    kind = TETRAHEDRON if cells[TETRAHEDRON] else TRIANGLE
    if not cells[kind]:
        sys.exit(f"conforming_packing: the mesh of {path} has no triangles or tetrahedra")
    curve_nodes = np.unique(np.array(cells[LINE], dtype=int))
    return np.array(xyz), np.array(cells[kind]), curve_nodes


def mesh_edges(cells):
    n = cells.shape[1]
    pairs = np.concatenate([cells[:, [i, j]] for i in range(n) for j in range(i + 1, n)])
    return np.unique(np.sort(pairs, axis=1), axis=0)


def boundary_segments(triangles):
    """Edges of exactly one triangle, each with that triangle's third node."""
    owner = {}
    for t in triangles:
        for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
            key = (min(t[i], t[j]), max(t[i], t[j]))
            owner[key] = None if key in owner else t[k]
    return [(a, b, c) for (a, b), c in owner.items() if c is not None]


def second_layer(p, triangles, keep, size):
    """Apexes of the equilateral triangles on the boundary segments, inwards; where two come
    closer than 0.7 SIZE (convex corners) their midpoint, and none closer than that to a node
    of KEEP (curves inside the body that reach the boundary)."""
    from scipy.spatial import cKDTree
    apex = []
    for a, b, c in boundary_segments(triangles):
        t = p[b] - p[a]
        normal = np.array([-t[1], t[0]]) / np.linalg.norm(t)
        if np.dot(p[c] - p[a], normal) < 0:
            normal = -normal
        apex.append(0.5 * (p[a] + p[b]) + np.sqrt(3) / 2 * np.linalg.norm(t) * normal)
    apex = merge_close(np.array(apex), size)
    if len(keep):
        apex = apex[cKDTree(p[keep]).query(apex)[0] > 0.7 * size]
    return apex


def merge_close(apex, size, within=0.7, normals=None):
    """apexes of the second layer: two closer than WITHIN SIZE (at a convex corner) become their
    midpoint; with the NORMALS of their faces (3d), only two whose faces differ by more than 37
    degrees (across a convex edge), not two neighbours on one face"""
    from scipy.spatial import cKDTree
    merged = set()
    for i, j in sorted(cKDTree(apex).query_pairs(within * size)):
        across = normals is None or np.dot(normals[i], normals[j]) < 0.8
        if across and i not in merged and j not in merged:
            apex[i] = 0.5 * (apex[i] + apex[j])
            merged.add(j)
    return np.delete(apex, sorted(merged), axis=0)


def boundary_faces(tetrahedra):
    """Faces of exactly one tetrahedron, each with that tetrahedron's fourth node."""
    owner = {}
    for t in tetrahedra:
        for k in range(4):
            key = tuple(sorted(t[i] for i in range(4) if i != k))
            owner[key] = None if key in owner else t[k]
    return [(key, c) for key, c in owner.items() if c is not None]


def second_layer_3d(p, faces, boundary, size):
    """Where the layer under a 3d surface starts: the apexes of regular tetrahedra on the boundary
    faces (FACES of boundary_faces, whose nodes are BOUNDARY), inwards, as the next layer of a
    close packing sits over every other triangle of its surface layer; two on either side of a
    convex edge merged, as in 2d at a convex corner. Taken greedily outwards from one face, none
    closer than 0.8 SIZE to one taken or to a boundary node: on a regular triangulation that
    picks every other triangle (its neighbours across an edge are 0.58 of a side away, those
    across a node one side)."""
    from scipy.spatial import cKDTree
    if not faces:
        return np.zeros((0, 3))
    apex, normals = [], []
    for nodes, c in faces:
        a, b, e = p[list(nodes)]
        normal = np.cross(b - a, e - a)
        normal /= np.linalg.norm(normal)
        if np.dot(p[c] - a, normal) < 0:
            normal = -normal
        side = (np.linalg.norm(b - a) + np.linalg.norm(e - b) + np.linalg.norm(a - e)) / 3
        apex.append((a + b + e) / 3 + math.sqrt(2.0 / 3.0) * side * normal)
        normals.append(normal)
    # across a convex edge the apexes of the two sides' faces meet 0.75 of a side apart
    apex = merge_close(np.array(apex), size, 0.8, np.array(normals))
    apex = apex[cKDTree(p[boundary]).query(apex)[0] > 0.8 * size]
    if not len(apex):
        return apex
    order = np.argsort(np.linalg.norm(apex - apex[0], axis=1))
    near = cKDTree(apex).query_ball_point(apex, 0.8 * size)
    taken = np.zeros(len(apex), dtype=bool)
    blocked = np.zeros(len(apex), dtype=bool)
    for i in order:
        if not blocked[i]:
            taken[i] = True
            blocked[near[i]] = True
    return apex[taken]


def inside_tetrahedra(p, tetrahedra):
    """A test whether points lie in the union of the tetrahedra: the barycentric coordinates in
    the tetrahedra whose centroids are nearest."""
    from scipy.spatial import cKDTree
    corners = p[tetrahedra]
    base = corners[:, 0]
    inverse = np.linalg.inv(np.transpose(corners[:, 1:] - base[:, None], (0, 2, 1)))
    tree = cKDTree(corners.mean(axis=1))

    def inside(q):
        candidates = tree.query(q, k=min(16, len(tetrahedra)))[1]
        local = np.einsum("nkij,nkj->nki", inverse[candidates], q[:, None] - base[candidates])
        within = (local >= -1e-9).all(axis=2) & (local.sum(axis=2) <= 1 + 1e-9)
        return within.any(axis=1)
    return inside


def fcc_lattice(lo, hi, size):
    """The sites of a face-centred cubic lattice of nearest-neighbour distance SIZE in the box
    lo .. hi."""
    cube = math.sqrt(2.0) * size
    axes = [np.arange(lo[k], hi[k] + cube, cube) for k in range(3)]
    corners = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    basis = 0.5 * cube * np.array([[0, 0, 0], [0, 1, 1], [1, 0, 1], [1, 1, 0]])
    return (corners[:, None, :] + basis[None]).reshape(-1, 3)


def surface_layers_on_lattice(xyz, tetrahedra, size):
    """The 3d packing: the boundary nodes fixed; under them the layer of second_layer_3d and,
    further in, an fcc lattice of nearest-neighbour distance SIZE, both relaxed (a lattice's
    springs balance: only the band near the surface moves). Returns the points and their
    tetrahedra inside the body, those of almost no volume (four nodes on one face) left out."""
    from scipy.spatial import Delaunay, cKDTree
    faces = boundary_faces(tetrahedra)
    boundary = np.unique([n for nodes, _ in faces for n in nodes])
    inside = inside_tetrahedra(xyz, tetrahedra)
    apex = second_layer_3d(xyz, faces, boundary, size)
    apex = apex[inside(apex)]
    lattice = fcc_lattice(xyz.min(axis=0), xyz.max(axis=0), size)
    lattice = lattice[inside(lattice)]
    lattice = lattice[(cKDTree(np.concatenate([xyz[boundary], apex])).query(lattice)[0]
                       > 0.9 * size) & (cKDTree(xyz[boundary]).query(lattice)[0] > 1.3 * size)]
    points = relax(np.concatenate([xyz[boundary], apex, lattice]), len(boundary), xyz[boundary],
                   inside, size, close_pairs)
    simplices = Delaunay(points).simplices
    corners = points[simplices]
    volume = np.abs(np.linalg.det(corners[:, 1:] - corners[:, :1])) / 6
    regular = size**3 / (6 * math.sqrt(2))
    simplices = simplices[inside(corners.mean(axis=1)) & (volume > 0.05 * regular)]
    return points, simplices


def delaunay_edges(points, rest):
    """The edges of the Delaunay triangulation, each a spring whatever its length."""
    from scipy.spatial import Delaunay
    return mesh_edges(Delaunay(points).simplices)


def close_pairs(points, rest):
    """The pairs closer than REST and those that may come closer within 5 steps: in 3d far
    cheaper than a triangulation, and a spring longer than REST does not push."""
    from scipy.spatial import cKDTree
    return cKDTree(points).query_pairs(1.1 * rest, output_type="ndarray")


def relax(points, nfixed, boundary, inside, size, springs=delaunay_edges):
    """Repulsive springs between neighbours (the edges of the Delaunay triangulation, or the
    pairs of SPRINGS) move the points after the first nfixed; a move that would leave the body
    (inside(points) false) is not made. Only points near the boundary points can leave it within
    the 5 steps between neighbour searches (a step moves a point by a small part of SIZE), so
    only those are tested."""
    from scipy.spatial import cKDTree
    rest = 1.2 * size
    free = np.arange(len(points)) >= nfixed
    boundary_tree = cKDTree(boundary)
    ok = free.copy()
    for step in range(RELAX_STEPS):
        if step % 5 == 0:
            edges = springs(points, rest)
            near = free & (boundary_tree.query(points)[0] < 3.0 * size)
        dv = points[edges[:, 0]] - points[edges[:, 1]]
        length = np.linalg.norm(dv, axis=1)
        push = (np.maximum(rest - length, 0.0) / length)[:, None] * dv
        force = np.zeros_like(points)
        np.add.at(force, edges[:, 0], push)
        np.add.at(force, edges[:, 1], -push)
        moved = points + 0.2 * force
        ok[:] = free
        ok[near] = inside(moved[near])
        points[ok] = moved[ok]
    return points


def regular_surface_layers(xyz, triangles, curve_nodes, size):
    """The 2d packing: boundary nodes, the second layer, the nodes of inner curves fixed; the
    other mesh nodes beyond 1.3 SIZE from the boundary relaxed. Returns the points (N x 3) and
    their triangulation inside the body."""
    from matplotlib.tri import Triangulation
    from scipy.spatial import Delaunay, cKDTree
    p = xyz[:, :2]
    segments = boundary_segments(triangles)
    boundary = np.unique([s[:2] for s in segments])
    inner_curves = np.setdiff1d(curve_nodes, boundary)
    finder = Triangulation(p[:, 0], p[:, 1], triangles).get_trifinder()

    def inside(q):
        return finder(q[:, 0], q[:, 1]) >= 0

    apex = second_layer(p, triangles, inner_curves, size)
    apex = apex[inside(apex)]
    rest = np.setdiff1d(np.unique(triangles), np.concatenate([boundary, inner_curves]))
    rest = rest[cKDTree(p[boundary]).query(p[rest])[0] > 1.3 * size]
    fixed = np.concatenate([p[boundary], p[inner_curves], apex])
    points = relax(np.concatenate([fixed, p[rest]]), len(fixed), p[boundary], inside, size)
    simplices = Delaunay(points).simplices
    centroids = points[simplices].mean(axis=1)
    return np.c_[points, np.zeros(len(points))], simplices[inside(centroids)]


def packing(xyz, cells):
    """Diameters (mean incident edge length) and used nodes (a mesh may hold unused points)."""
    edges = mesh_edges(cells)
    length = np.linalg.norm(xyz[edges[:, 0]] - xyz[edges[:, 1]], axis=1)
    total = np.zeros(len(xyz))
    count = np.zeros(len(xyz))
    for side in (0, 1):
        np.add.at(total, edges[:, side], length)
        np.add.at(count, edges[:, side], 1)
    used = count > 0
    diameter = np.where(used, total / np.maximum(count, 1), 0.0)
    gap = length - 0.5 * (diameter[edges[:, 0]] + diameter[edges[:, 1]])
    smaller = np.minimum(diameter[edges[:, 0]], diameter[edges[:, 1]])
    return diameter, used, float(np.max(gap / smaller)), len(edges)


def rounded_up(value, digits=4):
    """VALUE rounded up to DIGITS significant digits: a skin printed this way is enough."""
    scale = 10.0 ** (math.floor(math.log10(value)) - digits + 1)
    return math.ceil(value / scale * (1 - 1e-12)) * scale


def write_data(path, xyz, diameter, dimension, size):
    lo = xyz.min(axis=0) - size
    hi = xyz.max(axis=0) + size
    if dimension == 2:
        lo[2], hi[2] = -0.5 * size, 0.5 * size
    with open(path, "w") as f:
        f.write(f"LAMMPS data file: conforming packing of {len(xyz)} elements "
                "(scripts/conforming_packing.py)\n\n")
        f.write(f"{len(xyz)} atoms\n1 atom types\n\n")
        for k, axis in enumerate("xyz"):
            f.write(f"{lo[k]!r} {hi[k]!r} {axis}lo {axis}hi\n")
        f.write("\nAtoms # mca\n\n")
        for i, (p, dia) in enumerate(zip(xyz, diameter)):
            z = 0.0 if dimension == 2 else p[2]
            f.write(f"{i + 1} 1 {dia!r} 1.0 0 0 0 0 0 {p[0]!r} {p[1]!r} {z!r}\n")


def main(argv):
    if len(argv) < 3 or (len(argv) - 3) % 3:
        sys.exit(__doc__)
    geo, out, size = argv[0], argv[1], float(argv[2])
    setnumbers = argv[3:]
    if not os.path.exists(geo):
        sys.exit(f"conforming_packing: no file {geo}")
    if not size > 0:
        sys.exit(f"conforming_packing: the element size must be positive, not {argv[2]}")
    install_missing_packages()
    try:
        import matplotlib.tri  # noqa: F401
        import scipy.spatial  # noqa: F401
    except ImportError as missing:
        sys.exit(f"conforming_packing: {missing} (Debian: apt-get install python3-scipy "
                 "python3-matplotlib)")
    xyz, cells, curve_nodes = mesh(geo, size, setnumbers)
    dimension = 3 if cells.shape[1] == 4 else 2
    if dimension == 2:
        xyz, cells = regular_surface_layers(xyz, cells, curve_nodes, size)
    else:
        xyz, cells = surface_layers_on_lattice(xyz, cells, size)
    diameter, used, worst_gap, nedges = packing(xyz, cells)
    xyz, diameter = xyz[used], diameter[used]
    write_data(out, xyz, diameter, dimension, size)
    tolerance = round(worst_gap + 0.02, 2)
    print(f"conforming_packing: {len(xyz)} elements ({dimension}d), {nedges} edges, "
          f"diameters {diameter.min() / size:.3f} to {diameter.max() / size:.3f} of {size:g}; "
          f"bonding every edge needs tolerance {tolerance:g} and a skin of at least "
          f"{rounded_up(tolerance * diameter.max()):.4g}")


if __name__ == "__main__":
    main(sys.argv[1:])
