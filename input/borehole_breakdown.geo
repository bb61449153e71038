// A 0.2 m borehole in a 2 m x 2 m block, refined towards the wall.
W = 1; R = 0.1;
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Point(5) = {0, 0, 0}; Point(6) = {R, 0, 0}; Point(7) = {0, R, 0}; Point(8) = {-R, 0, 0}; Point(9) = {0, -R, 0};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Field[1] = Distance; Field[1].CurvesList = {5, 6, 7, 8}; Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.005; Field[2].SizeMax = 0.08;
Field[2].DistMin = 0.05; Field[2].DistMax = 0.7;
Background Field = 2;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Physical Curve("wall") = {5, 6, 7, 8};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
