// Granite disc of the heterogeneous-granite DEM study ("Hydraulic fracturing simulation for heterogeneous granite
// by discrete element method") with a weak layer through the hole at 30 degrees, out to 30 mm on both sides
// (give it its strength with -mech_curve_layer_...). Otherwise as granite_disc.geo: 75 mm diameter,
// a 6 mm injection hole at its centre.
R = 0.0375; r = 0.003; L = 0.030; c = Cos(Pi / 6); s = Sin(Pi / 6);
Point(1) = {0, 0, 0};
Point(2) = {R, 0, 0}; Point(3) = {0, R, 0}; Point(4) = {-R, 0, 0}; Point(5) = {0, -R, 0};
Point(6) = {r, 0, 0}; Point(7) = {0, r, 0}; Point(8) = {-r, 0, 0}; Point(9) = {0, -r, 0};
Point(10) = {r * c, r * s, 0}; Point(11) = {L * c, L * s, 0};
Point(12) = {-r * c, -r * s, 0}; Point(13) = {-L * c, -L * s, 0};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Circle(5) = {6, 1, 10}; Circle(9) = {10, 1, 7}; Circle(6) = {7, 1, 8}; Circle(7) = {8, 1, 12};
Circle(10) = {12, 1, 9}; Circle(8) = {9, 1, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 9, 6, 7, 10, 8};
Plane Surface(1) = {1, 2};
Line(11) = {10, 11}; Line(12) = {12, 13}; Curve{11, 12} In Surface{1};
Physical Curve("layer") = {11, 12};
Physical Curve("rim") = {1, 2, 3, 4};
Physical Curve("hole") = {5, 9, 6, 7, 10, 8};
Physical Surface("rock") = {1};
