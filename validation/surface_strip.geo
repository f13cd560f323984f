// The strip of validation/in.surface_bar in 2d (48 x 12 d) for scripts/conforming_packing.py:
// the outline of the element centres, the strip inset by half the row spacing of a hexagonal
// packing, sqrt(3)/4 d (scripts/validate-surfaces.sh).
DefineConstant[ d = 1e-3, L = 48e-3, W = 12e-3 ];
inset = Sqrt(3) / 4 * d;
Point(1) = {inset, inset, 0};
Point(2) = {L - inset, inset, 0};
Point(3) = {L - inset, W - inset, 0};
Point(4) = {inset, W - inset, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Mesh.Algorithm = 6;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
