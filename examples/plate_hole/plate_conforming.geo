// The plate with a hole for scripts/conforming_packing.py: the surface of the element centres,
// which is the body (the plate of plate_geometry.lmp with the nominal circular hole of radius a,
// as validation/fem/plate.py meshes it) inset by half a layer, h/2 = sqrt(3)/4 d. Hole centre at
// the origin; the plate spans -X..X along the load and -Yb..Yt across it. in.plate_hole_conforming
// passes the numbers.
DefineConstant[ a = 6e-3, d = 1e-3, X = 48.5e-3, Yt = 48.0e-3, Yb = 48.6e-3 ];
inset = Sqrt(3) / 4 * d;
R = a + inset;
Point(1) = {0, 0, 0};
Point(2) = {R, 0, 0};
Point(3) = {0, R, 0};
Point(4) = {-R, 0, 0};
Point(5) = {0, -R, 0};
Circle(1) = {2, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 5};
Circle(4) = {5, 1, 2};
Point(6) = {-X + inset, -Yb + inset, 0};
Point(7) = {X - inset, -Yb + inset, 0};
Point(8) = {X - inset, Yt - inset, 0};
Point(9) = {-X + inset, Yt - inset, 0};
Line(5) = {6, 7};
Line(6) = {7, 8};
Line(7) = {8, 9};
Line(8) = {9, 6};
Curve Loop(1) = {5, 6, 7, 8};
Curve Loop(2) = {1, 2, 3, 4};
Plane Surface(1) = {1, 2};
Mesh.Algorithm = 6;
Mesh.Smoothing = 30;    // Laplacian smoothing: regular hexagonal patches
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
