// An 8 mm cube for scripts/conforming_packing.py (gmsh's surface nodes at spacing d, the layer
// under them and an fcc interior relaxed): the surface of the element centres, the cube inset by
// half the layer spacing of regular tetrahedra, sqrt(2/3)/2 d. unittest/data/conforming_cube.data is
//   /usr/bin/python3 scripts/conforming_packing.py unittest/data/conforming_cube.geo \
//     unittest/data/conforming_cube.data 1e-3
SetFactory("OpenCASCADE");
DefineConstant[ L = 8e-3, d = 1e-3 ];
inset = Sqrt(2/3) / 2 * d;
Box(1) = {inset, inset, inset, L - 2*inset, L - 2*inset, L - 2*inset};
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
