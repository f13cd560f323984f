// The notched bar for scripts/conforming_packing.py (in.notched_bar -var packing conforming): the
// surface of the element centres. The body is the lattice bar's outline (the union of its cells:
// -d/2 <= x <= 60.5 d, -sqrt(3)/4 d <= y <= 19 sqrt(3)/2 d + sqrt(3)/4 d) with two semicircular
// notches of radius R = 3 d centred on its edges at x = 30 d; the centres' surface is that body
// inset by half a layer, h = sqrt(3)/4 d. Two element columns at each end are the grips: the
// lines x = xg1, xg2 carry the first free column (in.notched_bar's grips are the elements
// beyond them; validation/fem/notched.py makes the grip faces half a layer further out).
DefineConstant[ d = 1e-3 ];
h = Sqrt(3) / 4 * d;
x0 = -0.5 * d + h;
x1 = 60.5 * d - h;
yt = 19 * Sqrt(3) / 2 * d;
R = 3 * d + h;                      // notch radius of the centres' surface
w = Sqrt(R * R - h * h);            // half width of a notch on the lines y = 0, yt
xg1 = x0 + Sqrt(3) * d;
xg2 = x1 - Sqrt(3) * d;
Point(1) = {x0, 0, 0};
Point(2) = {xg1, 0, 0};
Point(3) = {30 * d - w, 0, 0};
Point(4) = {30 * d, -h + R, 0};
Point(5) = {30 * d + w, 0, 0};
Point(6) = {xg2, 0, 0};
Point(7) = {x1, 0, 0};
Point(8) = {x1, yt, 0};
Point(9) = {xg2, yt, 0};
Point(10) = {30 * d + w, yt, 0};
Point(11) = {30 * d, yt + h - R, 0};
Point(12) = {30 * d - w, yt, 0};
Point(13) = {xg1, yt, 0};
Point(14) = {x0, yt, 0};
Point(15) = {30 * d, -h, 0};        // notch centres
Point(16) = {30 * d, yt + h, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Circle(3) = {3, 15, 4};
Circle(4) = {4, 15, 5};
Line(5) = {5, 6};
Line(6) = {6, 7};
Line(7) = {7, 8};
Line(8) = {8, 9};
Line(9) = {9, 10};
Circle(10) = {10, 16, 11};
Circle(11) = {11, 16, 12};
Line(12) = {12, 13};
Line(13) = {13, 14};
Line(14) = {14, 1};
Line(15) = {2, 13};
Line(16) = {6, 9};
Curve Loop(1) = {1, 15, 13, 14};
Curve Loop(2) = {2, 3, 4, 5, 16, 9, 10, 11, 12, -15};
Curve Loop(3) = {6, 7, 8, -16};
Plane Surface(1) = {1};
Plane Surface(2) = {2};
Plane Surface(3) = {3};
Mesh.Algorithm = 6;
Mesh.Smoothing = 30;    // Laplacian smoothing: regular hexagonal patches
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeExtendFromBoundary = 0;
