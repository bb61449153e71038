// Brazilian disc, 50 mm diameter, loaded through two 10-degree platen arcs. The loaded diameter is a
// mesh line, so that a crack along it can follow straight element edges (on a mesh with no edges
// there the crack must zig-zag across edges at up to 30 degrees, where the biaxial stress of the test
// leaves little tension, and the peak load comes out 30-40 % high).
R = 0.025;
alpha = 5 * Pi / 180;
Point(1) = {0, 0, 0};
Point(2) = { R * Sin(alpha),  R * Cos(alpha), 0};
Point(3) = {-R * Sin(alpha),  R * Cos(alpha), 0};
Point(4) = {-R * Sin(alpha), -R * Cos(alpha), 0};
Point(5) = { R * Sin(alpha), -R * Cos(alpha), 0};
Point(6) = {0, R, 0};
Point(7) = {0, -R, 0};
Circle(1) = {2, 1, 6};
Circle(5) = {6, 1, 3};
Circle(2) = {3, 1, 4};
Circle(3) = {4, 1, 7};
Circle(6) = {7, 1, 5};
Circle(4) = {5, 1, 2};
Line(7) = {7, 1};
Line(8) = {1, 6};
Curve Loop(1) = {1, 5, 2, 3, 6, 4};
Plane Surface(1) = {1};
Curve{7, 8} In Surface{1};
Physical Curve("top_platen") = {1, 5};
Physical Curve("bottom_platen") = {3, 6};
Physical Curve("rim") = {2, 4};
Physical Point("centre") = {1};
Physical Surface("rock") = {1};
