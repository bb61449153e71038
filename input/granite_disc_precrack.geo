// Granite disc of the heterogeneous-granite DEM study ("Hydraulic fracturing simulation for heterogeneous granite
// by discrete element method") with a pre-existing crack: a 10 mm joint from the hole wall at 45 degrees.
// Otherwise as granite_disc.geo: 75 mm diameter, a 6 mm injection hole at its centre.
R = 0.0375; r = 0.003; L = 0.010; c = Cos(Pi / 4); s = Sin(Pi / 4);
Point(1) = {0, 0, 0};
Point(2) = {R, 0, 0}; Point(3) = {0, R, 0}; Point(4) = {-R, 0, 0}; Point(5) = {0, -R, 0};
Point(6) = {r, 0, 0}; Point(7) = {0, r, 0}; Point(8) = {-r, 0, 0}; Point(9) = {0, -r, 0};
Point(10) = {r * c, r * s, 0}; Point(11) = {(r + L) * c, (r + L) * s, 0};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Circle(5) = {6, 1, 10}; Circle(9) = {10, 1, 7}; Circle(6) = {7, 1, 8}; Circle(7) = {8, 1, 9}; Circle(8) = {9, 1, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 9, 6, 7, 8};
Plane Surface(1) = {1, 2};
Line(10) = {10, 11}; Curve{10} In Surface{1};
Physical Curve("precrack") = {10};
Physical Curve("rim") = {1, 2, 3, 4};
Physical Curve("hole") = {5, 9, 6, 7, 8};
Physical Surface("rock") = {1};
