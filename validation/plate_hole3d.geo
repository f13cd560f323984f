// The 3d plate with a central through-hole of validation/in.plate_hole3d, for
// scripts/conforming_packing.py: the surface of the element centres, which is the body (the
// nominal plate 2X x 2Y x 2T with the hole of radius a along z, centred at the origin, as
// validation/fem/plate3d.py meshes it) inset by half the layer spacing of regular tetrahedra,
// sqrt(2/3)/2 d (the hole grows by as much). in.plate_hole3d passes the numbers.
SetFactory("OpenCASCADE");
DefineConstant[ a = 6e-3, d = 1e-3, X = 18e-3, Y = 18e-3, T = 1.5e-3 ];
inset = Sqrt(2/3) / 2 * d;
Box(1) = {-X + inset, -Y + inset, -T + inset, 2*(X - inset), 2*(Y - inset), 2*(T - inset)};
Cylinder(2) = {0, 0, -2*T, 0, 0, 4*T, a + inset};
BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
