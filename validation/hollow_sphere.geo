// The hollow sphere of validation/in.hollow_sphere (packing conforming) for
// scripts/conforming_packing.py: the surfaces of the element centres, which are the shell's
// (inner radius a, outer b) inset by half the layer spacing of regular tetrahedra,
// sqrt(2/3)/2 d, as unittest/data/conforming_cube.geo. in.hollow_sphere passes the numbers.
SetFactory("OpenCASCADE");
DefineConstant[ a = 6e-3, b = 12e-3, d = 1e-3 ];
inset = Sqrt(2/3) / 2 * d;
Sphere(1) = {0, 0, 0, b - inset};
Sphere(2) = {0, 0, 0, a + inset};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
