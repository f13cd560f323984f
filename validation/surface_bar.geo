// The bar of validation/in.surface_bar (L x W x W = 48 x 12 x 12 d) for
// scripts/conforming_packing.py: the surface of the element centres, the bar inset by half the
// layer spacing of regular tetrahedra, sqrt(2/3)/2 d (scripts/validate-surfaces.sh).
SetFactory("OpenCASCADE");
DefineConstant[ d = 1e-3, L = 48e-3, W = 12e-3 ];
inset = Sqrt(2/3) / 2 * d;
Box(1) = {inset, inset, inset, L - 2*inset, W - 2*inset, W - 2*inset};
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
