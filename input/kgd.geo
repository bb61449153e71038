// KGD: a plane-strain fracture fed at its centre. A short pre-existing notch (2 a0) at the well, and a
// straight path of crack elements with the rock's own toughness on either side of it, out to +-L, in a
// 2W x 2W block. The element sizes come from -mesh_size (far) and -mesh_refine_size (at the path).
W = 3; a0 = 0.1; L = 0.95;
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Point(5) = {-L, 0, 0}; Point(6) = {-a0, 0, 0}; Point(7) = {0, 0, 0}; Point(8) = {a0, 0, 0}; Point(9) = {L, 0, 0};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 9};
Curve{5, 6, 7, 8} In Surface{1};
Physical Curve("notch") = {6, 7};
Physical Curve("path") = {5, 8};
Physical Point("well") = {7};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
