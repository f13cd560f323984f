"""MCA through the LAMMPS Python module: a periodic fcc block of steel-like elements is
compressed hydrostatically by 1e-6 and the bulk modulus is read back from compute mca/atom.
Run with build/mca-python (it sets the module and library paths):

    build/mca-python examples/python/bulk_modulus.py
"""
import os
import numpy as np
from lammps import lammps, LMP_STYLE_ATOM, LMP_TYPE_ARRAY

here = os.path.dirname(os.path.abspath(__file__))
materials = os.path.join(here, "..", "..", "potentials", "test_materials.mca")
lmp = lammps(cmdargs=["-log", "none", "-screen", "none"])
lmp.command("plugin load " + os.path.join(os.environ.get("MCA_PLUGIN_DIR", "build"), "mcaplugin.so"))

d = 1e-3
lmp.commands_string(f"""
units si
atom_style mca
boundary p p p
lattice fcc {np.sqrt(2) * d}
region box block 0 3 0 3 0 3
create_box 1 box
create_atoms 1 box
set type 1 diameter {d}
comm_modify vel yes
neighbor 1e-5 bin
pair_style mca
pair_coeff * * {materials} steel_like
fix 1 all nve/sphere
timestep 1e-8
compute s all mca/atom sxx syy szz
run 0 post no
fix squeeze all deform 1 x erate -20 y erate -20 z erate -20 remap x
run 50 post no
unfix squeeze
run 0 post no
""")
stress = lmp.numpy.extract_compute("s", LMP_STYLE_ATOM, LMP_TYPE_ARRAY)
mean = stress.sum(axis=1).mean() / 3.0
strain = 3 * np.log(1 - 20 * 50 * 1e-8)
E, nu = 2.0e11, 0.3
K = E / (3 * (1 - 2 * nu))
print(f"{lmp.get_natoms()} elements: K measured {mean / strain:.6g} Pa, input {K:.6g} Pa, "
      f"ratio {mean / strain / K:.6f}")
lmp.close()
