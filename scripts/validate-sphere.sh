#!/usr/bin/env bash
# Validation: hollow elastic sphere (inner radius a, outer 2a) under internal pressure against
# Lame's solution at the element centres (issue 32): validation/in.hollow_sphere on the conforming
# packing at a = 6, 10 and 20 d and cut from an fcc lattice at a = 6 d, each run timed (CPU: user +
# system of mpirun and its ranks; wall), and the patch tests of validation/in.hollow_sphere_patch
# on each conforming packing (exact fields imposed, stresses at once), analysed by
# validation/hollow_sphere.py. Run files in validation/runs/sphere; writes doc/validation_sphere.md.
#   bash scripts/validate-sphere.sh
#   RESOLUTIONS="6 10" bash scripts/validate-sphere.sh    (the conforming packing's a / d)
#   ANALYSE_ONLY=1 bash scripts/validate-sphere.sh        (the page from the runs already there)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
runs=validation/runs/sphere
mkdir -p $runs
cd $runs
[ -n "${ANALYSE_ONLY:-}" ] || rm -f times.txt log.sphere_* sphere_* log.patch_* patch_*
cases=("conforming ${RESOLUTIONS:-6 10 20}" "lattice 6")
for case in "${cases[@]}"; do
  [ -n "${ANALYSE_ONLY:-}" ] && break
  read -r packing resolutions <<<"$case"
  for ra in $resolutions; do
    echo "[mca] hollow sphere, $packing packing, inner radius $ra elements" >&2
    log=log.sphere_${packing}_ra$ra
    # --bind-to none and yield: the 2 cores are shared with other jobs (scripts/validate.sh)
    /usr/bin/time -o run.time -f "%U %S %e" mpirun --bind-to none --mca mpi_yield_when_idle 1 \
      -np 2 "$MCA_BUILD_DIR/lmp" -in ../../in.hollow_sphere -var ra "$ra" -var packing $packing \
      -var vdir ../.. -log $log -screen none || { tail -n 20 $log >&2; exit 1; }
    echo "$packing $ra $(awk '/^SPHERE/ {print $4, $8}' $log) $(cat run.time)" >>times.txt
    rm -f run.time sphere_${packing}_ra${ra}_1.dump
    [ $packing = conforming ] || continue
    for field in uniform cavity lame; do
      mpirun --bind-to none --mca mpi_yield_when_idle 1 -np 2 "$MCA_BUILD_DIR/lmp" \
        -in ../../in.hollow_sphere_patch -var ra "$ra" -var field $field -var vdir ../.. \
        -log log.patch_${field}_ra$ra -screen none || { tail -n 20 log.patch_${field}_ra$ra >&2; exit 1; }
    done
  done
done
{
  echo "# Validation: hollow sphere under internal pressure"
  echo
  echo "Produced by \`bash scripts/validate-sphere.sh\` (validation/in.hollow_sphere,"
  echo "validation/in.hollow_sphere_patch, validation/hollow_sphere.geo, validation/hollow_sphere.py;"
  echo "run files in validation/runs/sphere)."
  echo "A hollow sphere of inner radius a and outer radius b = 2a, elastic steel (E = 200 GPa,"
  echo "nu = 0.3, validation/hollow_sphere.mca: no yield, no fracture), elements of size d. Two"
  echo "packings: the conforming one, whose surface layers lie on both spheres"
  echo "(scripts/conforming_packing.py keeps the surface nodes of gmsh's tetrahedra of side d on"
  echo "validation/hollow_sphere.geo, the surfaces of the element centres: the shell inset by half the"
  echo "layer spacing of regular tetrahedra, sqrt(2/3)/2 d; it starts the layer under them over every"
  echo "other surface triangle, fills the inside with an fcc lattice of nearest-neighbour distance d"
  echo "and relaxes both, as [howto_packing.md](howto_packing.md) says; the tool's printed tolerance"
  echo "and skin are used; its run time is in the CPU time), and an fcc lattice of"
  echo "nearest-neighbour distance d cut by \`region sphere\` and \`delete_atoms\` (a staircase bore)."
  echo "The internal pressure is one [fix mca/pressure](fix_mca_pressure.md) on the elements within"
  echo "2 d of the bore (only cells with an open side take it; each is pushed along the surface's"
  echo "normal from its own and its neighbours' open area vectors), ramped linearly to p = 100 MPa over"
  echo "10/omega and held for 30/omega, omega = 1.0103 c_p/a the breathing mode of the shell (the"
  echo "first root of the radial frequency equation of a sphere b = 2a, nu = 0.3); viscous damping"
  echo "(\`fix viscous\`, gamma = 2 m omega with the mean element mass) is critical for that mode, so"
  echo "that every underdamped mode decays as exp(-omega t). Time step 0.15 d/c_p (pair_style mca's"
  echo "limit is 0.4 d_min/c_p). The elements' stress tensors (compute mca/atom, the pressure's share"
  echo "on the open sides included) are written at 10, 20 and 30/omega of the hold."
  echo
  echo "Reference: Lame's solution, sigma_rr = p a^3/(b^3 - a^3) (1 - b^3/r^3), sigma_tt ="
  echo "p a^3/(b^3 - a^3) (1 + b^3/(2 r^3)), at the element centres (MCA's stresses are averages over"
  echo "the cells, and the surface rows' centres lie half a layer inside the body). Each element's"
  echo "radial stress is rhat.sigma.rhat, rhat the unit radial vector at its centre, its hoop stress"
  echo "(trace - sigma_rr)/2. Rows by the distance u = r - a (v = b - r) of the centre from the bore"
  echo "(the outer surface): the bore row u < 0.75 d and the outer row v < 0.75 d, the surface layers"
  echo "(the conforming packing puts their centres at 0.41 d, its next elements at 0.8 d and more);"
  echo "the interior is the rest, and in the profiles it is cut into shells of width d (the last one"
  echo "up to the outer row, 1 to 2 d wide). The ratio of each element's hoop stress to Lame's at its"
  echo "centre is averaged over a row or a shell."
  echo
  echo "Static: between the dumps at 20/omega and 30/omega of the hold the row means move by 1e-5"
  echo "or less and single elements by a small fraction of p (table below); most of the kinetic energy"
  echo "left (the log's thermo: ke, and v_kecm, that of the rigid translation) is the body's drift under"
  echo "the net force of the discrete pressure, which is not zero on a faceted bore (checks table)."
  echo
  echo "Which body the elements model: pair_style mca closes a surface cell half a layer beyond its"
  echo "centre, and hollow_sphere.geo insets the spheres by half the layer spacing of regular"
  echo "tetrahedra of side d; the cells' volume against the shell's, and where the loaded open sides"
  echo "lie, say whether the two agree (checks table). The bore radius R of the open sides follows"
  echo "from the elements' stresses: in static equilibrium the sum of V tr(sigma) over the elements"
  echo "(eq. 4 sums the bonds' virials about the centres, fix mca/pressure adds the open sides')"
  echo "is the moment of the pressure, p times the sum of x.n dA over the open sides, 4 pi p R^3 for"
  echo "a sphere of radius R. A bore at R < a and an outer surface beyond b lower every hoop stress"
  echo "against Lame's at the nominal radii, by 3.4 (a - R)/a at the bore (d ln sigma_tt / d ln a ="
  echo "3 + 3 a^3/(b^3 - a^3) for b = 2a); the ratios against Lame's solution for the body the cells"
  echo "fill (bore R, outer radius b' from the cells' volume) separate that from the surface layers'"
  echo "own error."
  echo
  echo "The trace scale of the surface rows (third table): pair_style mca gives a surface cell a"
  echo "trace scale below 1, and keeps 1 for a cell that is open towards listed neighbours it is not"
  echo "bonded to. On the concave bore the bore row's neighbours along the surface lie towards the"
  echo "hole (a chord of length s sinks by s^2/(2a)), and the packing needs a bonding tolerance of"
  echo "about 0.5, which lists pairs that share no cell face: the table gives how many surface"
  echo "elements keep 1 and what hoop stress they carry beside the rest of their row."
  echo
  echo "Patch tests (validation/in.hollow_sphere_patch, on each conforming packing): an exact field of"
  echo "the shell is imposed on the element centres and the stresses are evaluated at once (run 0),"
  echo "which separates what the elements make of a field from where they move to under the load."
  echo "Three fields: a uniform pressure p on both surfaces (sigma = -p I everywhere: no gradient);"
  echo "the cavity field u = B x/r^3 with the tractions it needs on both surfaces (sigma_rr ="
  echo "-4 G B/r^3, sigma_tt = 2 G B/r^3: no mean stress, and a gradient of 3/r); and Lame's, which"
  echo "is a uniform tension p a^3/(b^3 - a^3) plus the cavity field. Each row's mean hoop stress"
  echo "ratio against the field's at the centres and its mean-stress error, (tr(sigma)/3 - the"
  echo "field's)/p, are in the patch table below."
  echo
  echo "Before (commit 7696206, which added this page), pair_style mca counted a surface cell's"
  echo "open directions by its fabric's eigenvalues below 0.9, which took about half the elements of"
  echo "these irregular faces for edges (their tangential fabric scatters down to 0.8); now they are"
  echo "read from the cell's outward normal ([pair_style mca](pair_style_mca.md), \"Free surfaces\")."
  echo "The bore row then carried 0.910, 0.858 and 0.850 of Lame's hoop stress at a = 6, 10 and"
  echo "20 d, the outer row 0.930, 0.929 and 0.925, the second shell (0.75 .. 1.75 d) 0.894, 0.901"
  echo "and 0.904 (the tables below give the values now)."
  echo
  echo "Before the conforming packing had its own layer under the surface and its fcc interior"
  echo "(commit 936854a), the tool took gmsh's tetrahedra as they are: their interior nodes lie about"
  echo "1.4 d apart (the interior's mean diameter 1.37 d), the layer under the bore at 1.1 d from the"
  echo "bore row instead of the 0.82 d of a close packing. At a = 6, 10 and 20 d (5493, 23497 and"
  echo "175536 elements) the bore row carried 0.999, 0.976 and 0.971 of Lame's hoop stress, the"
  echo "second shell (0.75 .. 1.75 d) 0.859, 0.872 and 0.886, the interior 0.947, 0.973 and 0.987, the"
  echo "outer row 0.950, 0.958 and 0.965."
  echo
  echo "fix mca/pressure then pushed each element along its own cell's open area vector, which tilts"
  echo "against these irregular surfaces; it now pushes along the surface's normal, from that vector"
  echo "and those of its neighbours on the same surface"
  echo "([fix mca/pressure](fix_mca_pressure.md)). The lattice's bore row carried 0.779 of Lame's"
  echo "hoop stress with the former push, its outer row 0.783."
  echo
  /usr/bin/python3 ../../hollow_sphere.py
} >../../../doc/validation_sphere.md
cat ../../../doc/validation_sphere.md
