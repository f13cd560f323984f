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

What bounds the elastic step. Per bond and step the strain-trace pass reads the area and last
length of the record (16 bytes of its 96) and both positions, and takes a square root (and a
division, unless the elements are alike); the force pass reads and writes the whole record (96
bytes), reads both positions and angular velocities, writes both forces and torques, and takes
two divisions (1/r, the rotation of the stored shear stress; the 2x2 split of unlike elements a
third; the length comes from the first pass). At 6 records per element that is the record
traffic per element-step given above, a small part of what one core's memory moves. The build
targets baseline x86-64 (SSE2: no FMA, no AVX, as LAMMPS' own is built), and the annotation
above puts nearly all of each pass's samples on the arithmetic and on moves (the loads and
stores of records, atoms and sums, and the register copies that SSE2's two-operand instructions
need; a few are spilled registers): with the data in the caches (the 4000-element row of the
table) the loop runs at the rate of its floating-point work, bound by the number of
instructions the core retires, not by memory traffic or the divider. Larger packings run slower
against gran/hooke/history (the table; the rates vary by 10-30% from run to run here): the
record traffic is far below what a core copies, but the loads of the partners' positions, spins
and forces, spread over the atom arrays, wait on memory once they leave the caches.

The elastic step takes two passes over the pairs and the fracture step four: each needs a sum
over the neighbours' bonds that the pass before completes (doc/benchmarks.md, "What MCA does
per step"). In the OpenMP runs the pair style's own communications (four per step with
plasticity, seven with fracture) are serial: LAMMPS calls their pack and unpack once per swap,
about a thousand ghosts each here, too little work for threads to pay.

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
