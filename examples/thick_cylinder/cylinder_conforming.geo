// The ring of in.cylinder for scripts/conforming_packing.py (packing conforming): the surfaces
// of the element centres, which are the ring's (inner radius a, outer b) inset by half a layer,
// h/2 = sqrt(3)/4 d. in.cylinder passes the numbers.
DefineConstant[ a = 10e-3, b = 20e-3, d = 1e-3 ];
inset = Sqrt(3) / 4 * d;
Ri = a + inset;
Ro = b - inset;
Point(1) = {0, 0, 0};
Point(2) = {Ri, 0, 0};
Point(3) = {0, Ri, 0};
Point(4) = {-Ri, 0, 0};
Point(5) = {0, -Ri, 0};
Point(6) = {Ro, 0, 0};
Point(7) = {0, Ro, 0};
Point(8) = {-Ro, 0, 0};
Point(9) = {0, -Ro, 0};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 2};
Circle(5) = {6, 1, 7};
Circle(6) = {7, 1, 8};
Circle(7) = {8, 1, 9};
Circle(8) = {9, 1, 6};
Curve Loop(1) = {5, 6, 7, 8};
Curve Loop(2) = {1, 2, 3, 4};
Plane Surface(1) = {1, 2};
Mesh.Algorithm = 6;
Mesh.Smoothing = 30;    // Laplacian smoothing: regular hexagonal patches
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
