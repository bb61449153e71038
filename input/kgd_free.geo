// KGD on a free path: the kgd block (2W x 2W) with a band (2Lb x 2Hb) of breakable rock around the
// notch, meshed with unstructured triangles of one size all through (no mesh line along the axis;
// -mesh_refine band, -mesh_refine_size), the rock outside it unbreakable. A short notch (2 a0) at the
// well starts the fracture; where it goes from there is the rock's choice.
W = 3; a0 = 0.1; Lb = 1.3; Hb = 0.3;
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Point(5) = {-Lb, -Hb, 0}; Point(6) = {Lb, -Hb, 0}; Point(7) = {Lb, Hb, 0}; Point(8) = {-Lb, Hb, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Plane Surface(2) = {2};
Point(9) = {-a0, 0, 0}; Point(10) = {0, 0, 0}; Point(11) = {a0, 0, 0};
Line(9) = {9, 10}; Line(10) = {10, 11};
Curve{9, 10} In Surface{2};
Physical Curve("notch") = {9, 10};
Physical Point("well") = {10};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
Physical Surface("band") = {2};
