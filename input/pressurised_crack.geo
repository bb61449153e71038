// A 2 m pre-existing crack (half-length a = 1 m) in a 40 m block, fed at its centre: the coupled
// Sneddon problem (crack-face pressure from the flow, opening from the mechanics).
W = 20; a = 1;
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Point(5) = {-a, 0, 0}; Point(6) = {0, 0, 0}; Point(7) = {a, 0, 0};
Line(5) = {5, 6}; Line(6) = {6, 7};
Curve{5, 6} In Surface{1};
Transfinite Curve{5, 6} = 11;
Field[1] = Distance; Field[1].CurvesList = {5, 6}; Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.1; Field[2].SizeMax = 2;
Field[2].DistMin = 1; Field[2].DistMax = 12;
Background Field = 2;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Physical Curve("crack") = {5, 6};
Physical Point("well") = {6};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
