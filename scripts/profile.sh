#!/usr/bin/env bash
# Where the time of the benchmark scene goes: perf's sampled share of each function (1 rank, the
# whole run, setup included) for the pair_style mca variants of bench/in.bench. Installs perf from
# Debian if it is missing; perf needs kernel.perf_event_paranoid <= 2 (the default) to sample its
# own processes. Writes doc/profile.md.
#   bash scripts/profile.sh                 (STYLES="mca mcaplastic mcafracture", N=20, STEPS=400)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/build-dir.sh
bash scripts/build.sh >/dev/null
if ! command -v perf >/dev/null; then
  apt-get install -y -qq linux-perf >/dev/null
fi
STYLES=${STYLES:-mca mcaplastic mcafracture}
N=${N:-20}; STEPS=${STEPS:-400}
settings=$(bash scripts/lammps.sh | tail -n 1)
eval "export $settings"
out=doc/profile.md
data=$(mktemp -d)
{
  echo "# Profile of the pair loop"
  echo
  echo "Produced by \`bash scripts/profile.sh\`: \`perf record\` of \`bench/in.bench\` (periodic fcc,"
  echo "$((4 * N * N * N)) elements, $STEPS steps, 1 rank), the share of the samples of each function"
  echo "above 1% (setup included: cell construction and the first bonding are the voro++ and"
  echo "compute_cells rows). The inlined kernels (mca_pair.h, mca_contact.h, mca_physics.h,"
  echo "mca_fracture.h, mca_plasticity.h) count in the pass that calls them."
} >"$out"
for style in $STYLES; do
  (cd bench && LAMMPS_PLUGIN_PATH="$MCA_BUILD_DIR" perf record -q -o "$data/$style.data" "$LAMMPS_BUILD/lmp" \
     -in in.bench -var style "$style" -var n "$N" -var steps "$STEPS" -log none -echo none >/dev/null 2>&1)
  {
    echo
    echo "## $style"
    echo
    echo "| share | function |"
    echo "|---|---|"
    perf report -i "$data/$style.data" --no-children --sort symbol --stdio 2>/dev/null |
      awk '/^ +[0-9.]+%/ { p = $1; sub("%", "", p); if (p + 0 < 1.0) next;
             $1 = ""; $2 = ""; sub(/^ +/, ""); sub(/[ -]+$/, ""); printf "| %s%% | `%s` |\n", p, $0 }'
  } >>"$out"
done
# a pass instruction by instruction: how many, how many are scalar floating-point arithmetic,
# divisions and square roots, and moves (loads, stores, register copies; those to and from the
# stack: spilled registers), with their shares of the pass's samples
annotate_pass() {    # data file, pattern of the pass's symbol
  local symbol
  symbol=$(perf report -i "$1" --no-children --sort symbol --stdio 2>/dev/null |
    grep -o "std::_Function_handler<.*$2.*_M_invoke" | head -n 1)
  perf annotate -i "$1" --stdio -s "$symbol" 2>/dev/null |
    awk '/^ +[0-9.]+ +:/ { p = $1; n++; t += p
           if ($0 ~ /(div|sqrt)[sp]d/) { d += p; nd++ }
           if ($0 ~ /(add|sub|mul)sd/) { f += p; nf++ }
           if ($0 ~ /(add|sub|mul)pd/) { fp += p; nfp++ }
           if ($0 ~ /mov(sd|apd|upd|q) /) { m += p; nm++; if ($0 ~ /%rsp/) { sp += p; nsp++ } } }
         END { if (n == 0) { print "profile.sh: no annotated instructions of the pass" > "/dev/stderr"; exit 1 }
               printf "%d instructions: %d scalar additions, subtractions and multiplications holding %.0f%% of its samples, %d packed ones (two lanes) %.0f%%, %d divisions and square roots %.1f%%, %d moves %.0f%% (%d of them to or from the stack, %.0f%%)", n, nf, 100 * f / t, nfp, 100 * fp / t, nd, 100 * d / t, nm, 100 * m / t, nsp, 100 * sp / t }'
}
annotation=$(annotate_pass "$data/mca.data" 'eval<0, 0, 0, 0, 1>')
annotation_trial=""
if [ -f "$data/mcaplastic.data" ]; then
  annotation_trial=$(annotate_pass "$data/mcaplastic.data" 'eval<1, 1, 0, 0, 1>')
fi
rm -rf "$data"
# the elastic loop over packings from cache-sized to memory-sized: 4000, 32000, 108000 elements
{
  echo
  echo "## The elastic loop from cache-sized to memory-sized packings"
  echo
  echo "Element-steps per second of the loop time (1 rank, \`bench/in.bench\`, 1.6 M element-steps"
  echo "or more each), pair_style mca elastic and gran/hooke/history in the same script run, the"
  echo "fastest of 3 interleaved runs each:"
  echo
  echo "| elements | mca elastic | gran/hooke/history | ratio |"
  echo "|---|---|---|---|"
  for n in 10 20 30; do
    steps=$((1600000 / (4 * n * n * n))); [ "$steps" -lt 100 ] && steps=100
    rate() {
      (cd bench && LAMMPS_PLUGIN_PATH="$MCA_BUILD_DIR" "$LAMMPS_BUILD/lmp" -in in.bench -var style "$1" \
         -var n "$n" -var steps "$steps" -log none -echo none 2>&1) |
        awk -v e=$((4 * n * n * n)) -v s="$steps" '/^Loop time/ {printf "%.3g", e * s / $4}'
    }
    m=0; g=0
    for repeat in 1 2 3; do
      m=$(awk -v a="$m" -v b="$(rate mca)" 'BEGIN {print (b > a ? b : a)}')
      g=$(awk -v a="$g" -v b="$(rate gran)" 'BEGIN {print (b > a ? b : a)}')
    done
    [ "$n" = 20 ] && rate32k=$m
    awk -v e=$((4 * n * n * n)) -v m="$m" -v g="$g" 'BEGIN {printf "| %d | %.3g | %.3g | %.2f |\n", e, m, g, m / g}'
  done
  # what one core's memory moves: a 1 GiB array copied by numpy, read plus write, best of 5
  bandwidth=$(/usr/bin/python3 -c "
import time, numpy as np
a = np.ones(2**27); b = np.empty_like(a); best = 1e9
for _ in range(5):
    t = time.perf_counter(); np.copyto(b, a); best = min(best, time.perf_counter() - t)
print('%.1f' % (2 * a.nbytes / best / 1e9))")
  echo
  echo "One core of this machine copies memory at $bandwidth GB/s (read plus write, a 1 GiB array)."
  echo
  echo "\`perf annotate\` of the elastic force pass: $annotation. Of the elastic-plastic trial"
  echo "pass (the stresses and their sums, no forces): $annotation_trial. A long instruction's"
  echo "wait shows on the instructions that use its result, so the share of the divisions and"
  echo "square roots is a lower bound."
  # record traffic of the elastic step per element: 6 records of 96 bytes read and written by
  # the force pass, and the cache lines (64 bytes) of their first values read by the strain pass
  awk -v r="$rate32k" 'BEGIN {b = 6 * (2 * 96 + 64);
    printf "The elastic step moves some %.1f kB of pair records per element; at the 32000-element rate above that is %.1f GB/s.\n", b / 1000, b * r / 1e9}'

} >>"$out"
# two OpenMP threads: each thread's seconds in the parts of the step, from perf's samples of
# each thread (thread 0 is the process's first thread, thread 1 the other one that runs passes);
# perf samples the time steps only: the input switches it on after the setup run (run 0)
threads=$(mktemp -d)
frequency=4000
mkfifo "$threads/control" "$threads/ack"
printf 'include in.bench\nshell echo enable > %s\nrun %d pre no\nshell echo disable > %s\n' \
  "$threads/control" "$STEPS" "$threads/control" >"$threads/in.loop"
(cd bench && LAMMPS_PLUGIN_PATH="$MCA_BUILD_DIR" perf record -q -F "$frequency" -D -1 \
   --control="fifo:$threads/control,$threads/ack" -o "$threads/perf.data" "$LAMMPS_BUILD/lmp" \
   -in "$threads/in.loop" -var style mca -var n "$N" -var steps 0 -log none -echo none \
   -sf omp -pk omp 2 >/dev/null 2>&1)
{
  echo
  echo "## Two OpenMP threads: where each thread's time goes"
  echo
  echo "\`perf record\` of the time steps of the elastic scene above with \`-sf omp -pk omp 2\` ($STEPS"
  echo "steps after the setup, 1 rank), each thread's samples in the parts of the step, as seconds:"
  echo
  echo "| part of the step | thread 0 (s) | thread 1 (s) |"
  echo "|---|---|---|"
  perf report -i "$threads/perf.data" -n --no-children --sort pid,dso,sym --stdio 2>/dev/null |
    awk -v hz="$frequency" '
      /^ +[0-9.]+%/ {
        split($3, t, ":"); tid = t[1] + 0; n = $2; line = $0
        part = ""
        if (line ~ /_Function_handler.*PairMCA/) part = "the pair style'"'"'s passes and per-atom loops (on both threads)"
        else if (line ~ /PairMCA/) part = "the pair style'"'"'s communication, reductions and the rest of its compute()"
        else if (line ~ /reduce_thr/) part = "LAMMPS'"'"' sum of the per-thread forces and torques"
        else if (line ~ /FixNVESphereOMP::initial_integrate/) part = "fix nve/sphere/omp, first half-step"
        else if (line ~ /FixNVESphereOMP::final_integrate/) part = "fix nve/sphere/omp, second half-step"
        else if (line ~ /AtomVec::(pack|unpack)_(comm|reverse)/) part = "communication with the periodic images (serial)"
        else if (line ~ /Neighbor::check_distance/) part = "the neighbor check of every position (serial)"
        else if (line ~ /memset/) part = "fix OMP'"'"'s clearing of the per-thread forces and torques"
        else if (line ~ /libgomp/) part = "waiting in libgomp (for the other thread, or between parallel regions)"
        if (part == "") next
        s[part, tid] += n; if (!(part in seen)) { seen[part] = 1; order[++parts] = part }
        if (part ~ /passes/) passes[tid] += n
        if (first == "" || tid < first) first = tid
      }
      END {
        for (tid in passes) if (tid != first && (second == "" || passes[tid] > passes[second])) second = tid
        for (k = 1; k <= parts; k++) {
          printf "| %s | %.3f | %.3f |\n", order[k], s[order[k], first] / hz, s[order[k], second] / hz
          if (order[k] ~ /nve/) { nve0 += s[order[k], first]; nve1 += s[order[k], second] }
        }
        printf "\nBoth threads integrate the same number of elements (fix nve/sphere/omp splits them in two\n"
        printf "halves), and thread 1 takes %.1fx as long as thread 0 for its half. ", nve1 / nve0
      }'
  echo "Its rows of the"
  echo "positions, forces and torques were last written or read by thread 0: fix OMP clears each"
  echo "thread's copy of the forces and torques before the pair style runs, and thread 0's copy is"
  echo "\`atom->f\` and \`atom->torque\` themselves, all rows of them; the neighbor check and the"
  echo "communication read the positions on thread 0 alone. So every step those rows move between"
  echo "the two cores' caches and back. This is LAMMPS' own part of the step: pair_style zero in"
  echo "doc/benchmarks.md runs slower on 2 threads than on 1."
} >>"$out"
rm -rf "$threads"
cat >>"$out" <<'TEXT'

What the first profile of this kind showed, and what changed (the speeds are in doc/benchmarks.md):
- In the fracture scene the stress sums of the trial pass (`add_pair_stress`) took 23% of the
  samples as a function of their own: as a call, their small temporaries went through the stack
  and the loads stalled on store forwarding. Inlined, they are part of the trial pass.
- The elastic pass took two square roots and four divisions per bond: the length of the pair at
  the last step is now kept in the bond history (one double per bond), the stored tangential
  stress is turned by the exact smallest rotation, which needs no unit vector of the last step,
  and the strain trace takes its shares in units that need no 1/r.
- The bond criteria computed the tangential stress magnitude for the failure mode of every bond;
  the mode is now asked only of the bonds that break.
- The criteria took a square root and a division on both sides of every bond (the instructions
  waiting on them held 17% and 13% of the fracture pass's samples), and formed the pair-frame
  tensor to take its intensity: they now compare squares of its invariants (`fails_by_invariants()`,
  `pair_frame_invariants()`), and the ratios are taken only for the bonds that break, to pick the
  side that breaks them (7% off the fracture step for the squares, 7% more for the invariants,
  in interleaved runs; the same bond counts and energies).
- The plastic correction (eq. 10) rebuilt the averaged stress from all pairs; it now adds the
  change of the corrected pairs to the trial sums, and only where the step reads the corrected
  averaged stress (the fracture criteria, the lagged coupling): an elastic-plastic scene without
  them sums nothing in that pass, and output evaluates the averaged stress when asked, as in
  elastic scenes (about 10% of the elastic-plastic step). The elements' returns (M, the scale of
  the mean, the mean) are one record per atom, one cache line of the partner instead of three.
- `-fno-math-errno` spared the square roots their error branch while the loops took several per
  bond; with the one of the strain-trace pass left it no longer changed the speed (interleaved
  runs), and the plugin is built with LAMMPS' own flags (doc/benchmarks.md: gran/hooke/history
  does gain from it).
- The pair records moved from `FixNeighHistory` (14 doubles per pair of the neighbor list, in
  pages reached through per-atom pointers) to fix MCA/PAIRS: one array of the records in atom
  order, each pair once, with the partners' local indices beside it, compacted at a
  reneighboring only when atoms or records moved. A bonded scene without contacts builds no
  neighbor list during a run, and its speed does not depend on the skin (benchmark row
  "skin 0.001 m").
- The strain-trace pass leaves each bond's length of the step in the bond's record (in the slot
  of the contact distance, which a bond does not use), so the force pass and the passes of the
  plastic correction and the fracture criteria take no square root for bonds: the elastic step
  became about a fifth faster, with bitwise the same results.
- A scene without contacts and free surfaces keeps 12 values per record (96 bytes), not 14: the
  friction state and the bond-forming clock of a contact (or the contact-point offset of a
  surface bond, 15 values) are never read by its bonds. The elastic and the elastic-plastic scene
  use 96 bytes less per element (doc/benchmarks.md); their speed did not change measurably
  (interleaved runs, 32000 elements: the loop is not bound by the record traffic). Contacts keep
  13 values, 14 only where a friction law has a state (rate-and-state): the bond-forming clock
  comes before the Dieterich state in the record (files keep their order).
- Memory per element of the fracture scene, 1502 -> 1322 bytes: the averaged stress holds its own
  sums of (4) until they are divided by V (no array of stress sums; the plastic correction adds
  its changes weighted by q/V), the bond events are integers, the contact records have one value
  less (above), and the bonding takes its neighbours from a half list gathered per element (with
  contacts the contacts' own list, else an occasional one), not from a full list that LAMMPS
  kept between bondings. Of the 1322 bytes, 672 are the pair records (13 values each) with their
  partners' IDs and local indices, 31 fix MCA/PAIRS' per-atom arrays, 401 LAMMPS' per-atom
  arrays of the atom style, 122 LAMMPS' neighbor list of the contacts (42) with its bins and
  position copy, 34 the communication buffers and 62 the pair style's per-atom arrays (LAMMPS
  sizes per-atom arrays in steps of 16384 atoms: 1.31 slots per element between the two
  packings measured; the shares from the memory estimates of atom, neighbor, comm and modify).
- The turn of the stored tangential stress with the pair projected the result onto the new pair
  normal a second time; the smallest rotation already leaves it exactly tangential whatever part
  lies along the old axis (`rotate_with_pair()`, test), so round-off cannot accumulate a normal
  part. Without the second projection the force pass's chain of dependent operations is shorter:
  the elastic step is about 9% faster, the elastic-plastic one 7% (interleaved runs, the same
  results to round-off).
- The fracture criteria took the squared norm and the trace of each element's averaged stress
  on both sides of every bond. `pair_frame_invariants()` now takes the element's own squared
  stress intensity, 3/2 |s|^2 - 1/2 (tr s)^2, formed once per element and step (in the pair
  style's per-atom scratch array), and adds the pair's part: about 3% off the fracture step in
  interleaved runs; the examples' bond counts and energies did not change.
- `pair_style mca/omp` reduced each thread's copies of the sums over all owned and ghost atoms
  after every pass that has them. It now adds the range of atoms that thread's pairs touch (its
  elements and their partners), found in parallel when the layout of the records changes
  (`FixMCAPairs::layout_version()`: records added, removed or moved, partners resolved anew), and
  it splits the elements among the threads only then, not every step. The results are bitwise
  those of before.
- The scan for new contacts went over the whole contact list every step; it now visits only the
  rows that have pairs without a record (found at each reneighboring), so a bonded scene with
  contacts enabled (the fracture scene before its bonds break) scans none. Bitwise the same
  results; a serial part less in the OpenMP runs.
- The compiler vectorises none of the pair loops by itself (the annotations: no packed
  arithmetic). Where a bond does the same work twice, the two now go into the two lanes of the
  SSE2 registers, written with GCC's vector extensions, bit for bit the scalar results (tests;
  to round-off in a build that contracts into FMA, which the baseline build does not):
  the fracture criteria of both sides (`bond_fails()`, `pair_frame_invariants_of_sides()`),
  about 5% off the fracture step, the same bond counts; the stress sums of the trial and
  correction passes two components at a time (`add_scaled_tensor()`), 3% off the elastic-plastic
  step and 1.4% off the fracture one (interleaved runs). The same for the forces and torques
  (three components) made the elastic step 2% faster but the elastic-plastic one 1-3% and the
  fracture one 1% slower, and was not kept.
- The passes after the trial pass (the plastic correction, the fracture criteria) take each
  pair's length from its record, where `advance_pair()` left it (`finish_advanced_geometry()`),
  instead of a square root for every contact: bitwise the same results, the elastic-plastic step
  1-2% faster, the fracture one within the spread (interleaved runs).
- `elements_alike()` scans the radii every step, in the serial part of a threaded step: it now
  compares their bits with the first radius, a loop the compiler vectorises, instead of keeping
  a running minimum and maximum (1.4% of the elastic step on 1 thread, 2% on 2).
- Tried and not kept (interleaved runs): the trial pass of a fracture scene applying the forces
  and the passes after it only the changes of the corrected and the broken pairs, so that the
  criteria pass skips contacts (3.5% slower); open pairs far apart skipped before the square root
  of their length (a third of the fracture scene's records at its end; no change); prefetching
  the partners' positions, spins, forces and torques 8 records ahead (4% slower at 108000
  elements); the record's values reordered so that the strain-trace pass reads one cache line
  per record (no change at 108000 elements); LAMMPS' atom sorting in bins of 3 and 6 lattice
  constants (`atom_modify sort`: both MCA and gran/hooke/history slower at 108000 elements than
  in the lattice order of create_atoms); on 2 threads, each thread adding up the threads' copies
  of the sums for the rows of its own elements, which its pass left in its core's cache, instead
  of one half of the rows each (bitwise the same results, 0-1.4% faster, within the spread: the
  thread whose elements' rows the copies hold then does most of the adding).
The two passes of the elastic step and the four of the fracture step remain: each needs a sum
over the neighbours' bonds that the pass before completes (doc/benchmarks.md).

Where the elastic step's time goes now, and what bounds it. Per bond and step the strain-trace
pass reads the area and last length of the record (16 bytes of its 96) and both positions, and
takes a square root (and a division, unless the elements are alike); the force pass reads and
writes the whole record (96 bytes), reads both positions and angular velocities, writes both
forces and torques, and takes two divisions (1/r, the rotation of the stored shear stress; the
2x2 split of unlike elements a third; the length comes from the first pass). At 6
records per element that is the record traffic per element-step given above, a small part of
what one core's memory moves.
The build targets baseline x86-64 (SSE2: no FMA, no AVX, as LAMMPS' own is built), and the
annotation above shows the samples spread over the scalar arithmetic: with the data in the caches
(the 4000-element row of the table) the loop runs at the rate of its floating-point work (the
count above). Larger packings run slower against gran/hooke/history (the table; the rates vary
by 10-30% from run to run here): the record traffic is far below what a core copies, but the
loads of the partners' positions, spins and forces, spread over the atom arrays, wait on memory
once they leave the caches. With the records in the neighbor-list history the ratio fell from
1.1x to 0.53x over the same sizes (the benchmark quoted in issue 14).
Folding the three divisions into one (the two divisors times r need no 1/r, so one reciprocal
of their product with r gives all three) was tried and measured 15% slower on this machine (the
chain before that one division is longer than the two it saves). Also tried and measured no
faster (interleaved runs, within 1%): two bonds at a time in the two lanes of SSE2 registers
(the kernels as templates on their number type, the records and atoms gathered per lane: the
gathering and scattering cost what the packed arithmetic saves; a layout of the records by
field would be needed), an element's own force and torque summed over its records in registers
before one store, the later passes' geometry taken from the record (this step's vector, length
and inverse length) instead of the positions, and `-fno-trapping-math`; later, with the same
result: the 2x2 split without its division for pairs of one material (1/(G r) from the 1/r at
hand), an element's own share of the strain trace summed in a register, the fracture pass's
geometry from the record alone (bitwise the same results), the time step over r factored out of
the rotation term with the spin's factors combined and q = r/2 for equal radii (all three
together within the spread of the runs), the strain-trace shares without their division for
equal radii and moduli (half the pair's area times the change of its length to each side), and
the averaged stress divided by V as one reciprocal and six products. Later still, each slower:
the inverse length of a bond from its last step's by two Newton steps (no square root in the
strain-trace pass, no division in the force pass) 16% slower, the chains of dependent operations
being longer; the inverse length left in the record by the strain-trace pass (13 values) 2%; the
rotation's projection taken from the unscaled pair vector, so that it waits for no 1/r, 2-4%.
Reassociation (`-fassociative-math -fno-signed-zeros -fno-trapping-math`) made the elastic step
3% faster, but gran/hooke/history 1.6% faster too, and it changes every result at round-off; the
rate-and-state friction code out of line (it sits in the contact branch of the trial pass)
changed nothing. What did pay: the passes compiled for scenes whose elements are all alike
(one radius, one material; the benchmark's): q = r/2 on both sides, the splits without their
division, the rotation term from the sum of the spins, the strain-trace shares half the area
times the change of length, and one torque product for both elements, about 40 operations and
two divisions less per bond: the elastic step 12% faster, the elastic-plastic one 10%, the
fracture one 3% (interleaved runs); packings of several radii or materials keep the general
forms. Leaving parts out of the elastic force pass (wrong physics, for the timing
only) showed what they cost: forming the force and torque and adding them to both elements 21%
of the step (of it the partner's force and torque 8%, the torques of both 9%: each load, addition
and store counts), the turn of the stored tangential stress 10%, the stored work 4.5%.

So the loop is bound by the number of instructions the core retires, not by memory traffic or
the divider: the annotations above put nearly all of each pass's samples on scalar arithmetic
and on moves (the loads and stores of records, atoms and sums, and the register copies that SSE2's
two-operand instructions need; a few are spilled registers). What would go further is less
arithmetic per bond (a different formulation of the kinematics) or fewer instructions per
operation: the two lanes of SSE2 where a bond does the same work twice (above), AVX's
three-operand forms and FMA, which LAMMPS' own baseline build does not use
either, which is why a build for this machine's instruction set (`-march=native`) speeds
gran/hooke/history at least as much as MCA (tried in interleaved runs, LAMMPS and the plugin
built alike). In the OpenMP runs the pair style's own communications (four per step
with plasticity, seven with fracture) are serial: LAMMPS calls their pack and unpack once per
swap, about a thousand ghosts each here, too little work for threads to pay. Threads:
`pair_style mca/omp` (below, and doc/benchmarks.md).

## The OpenMP variant, and what a KOKKOS variant would need

Every pass of `PairMCA` is one loop over the pair iterator (`for_each_pair`,
`for_each_interacting`) whose body calls the kernels with plain arrays: `PairGeometry`,
`advance_pair`, `add_bond_work`, `strain_trace_shares` (mca_pair.h), the contact life cycle
(mca_contact.h), `bond_fails`, `failure_ratio`, `correct_pair_stress`, `radial_return` and the
friction laws. They touch no LAMMPS object and allocate nothing; the results go through `Accumulators` (forces,
torques, stress sums), and events (a broken or welded bond) are returned, not counted inside.
Each pass hands its loop to `run_pass()` with a sink for what it sums over pairs (forces,
torques, stress sums, strain traces, bond events, energy, virial, broken-bond rows), and each
per-atom loop to `for_atoms()`. `pair_style mca/omp` (pair_mca_omp.cpp) overrides just these:
ranges of elements with equal record counts per thread, the j-side sums in per-thread copies
(forces and torques in LAMMPS' `ThrData`) reduced in thread order after the pass, each over
the atoms its thread touched; the pair
records are written only by the pair's own iteration and need nothing. A device variant keeps
the bodies too and changes the plumbing around them:
- the j-side writes race between device threads: atomics or
  `Kokkos::Experimental::ScatterView`;
- the pair records live in one flat array of fix MCA/PAIRS, in atom order with the partners'
  local indices beside them: a KOKKOS variant can take it as a view as it is;
- the per-type tables (moduli, criteria, friction laws, forming rules) are trivially copyable
  except the hardening table of `Hardening` (a `std::vector`), which needs a flat copy on the
  device; the kernels call `std::sqrt`, `std::log`, `std::exp`, which a device build maps to
  `Kokkos::` functions through a macro in front of the inline functions;
- bond counts and store/local records need a reduction and a device-side append buffer;
- the pack/unpack functions per communication mode need their KOKKOS forms
  (`pack_forward_comm_kokkos`, ...);
- the cell geometry (voro++) runs only when bonds are made and stays on the host.
TEXT
cat "$out"
