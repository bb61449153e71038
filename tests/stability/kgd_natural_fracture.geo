// The kgd block with a natural fracture across the path: a 0.6 m pre-existing joint at x = 0.5 m,
// perpendicular to the path, which the hydraulic fracture reaches after about 0.02 s.
W = 3; a0 = 0.1; L = 0.95; X = 0.5; H = 0.3;
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Point(5) = {-L, 0, 0}; Point(6) = {-a0, 0, 0}; Point(7) = {0, 0, 0}; Point(8) = {a0, 0, 0}; Point(9) = {L, 0, 0};
Point(10) = {X, 0, 0}; Point(11) = {X, -H, 0}; Point(12) = {X, H, 0};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 10}; Line(9) = {10, 9};
Line(10) = {11, 10}; Line(11) = {10, 12};
Curve{5, 6, 7, 8, 9, 10, 11} In Surface{1};
Physical Curve("notch") = {6, 7};
Physical Curve("path") = {5, 8, 9};
Physical Curve("natural") = {10, 11};
Physical Point("well") = {7};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
