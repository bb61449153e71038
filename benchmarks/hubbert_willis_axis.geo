// The borehole_breakdown block as verification.hubbert_willis meshed it before its wall had radial edges all
// round (benchmarks/hubbert_willis_wall.py, verification_cases.py): h = 1.5 mm only where the cracks start
// (the wall on the x axis, along sigma_H), 6 mm on the rest of the wall, 8 cm far away.
W = 1; R = 0.1; hf = 0.0015; hw = 0.006; hc = 0.08;
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Point(5) = {0, 0, 0}; Point(6) = {R, 0, 0}; Point(7) = {0, R, 0}; Point(8) = {-R, 0, 0}; Point(9) = {0, -R, 0};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Field[1] = Distance; Field[1].PointsList = {6, 8};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = hf; Field[2].SizeMax = hc;
Field[2].DistMin = 0.015; Field[2].DistMax = 0.4;
Field[3] = Distance; Field[3].CurvesList = {5, 6, 7, 8}; Field[3].NumPointsPerCurve = 200;
Field[4] = Threshold; Field[4].InField = 3; Field[4].SizeMin = hw; Field[4].SizeMax = hc;
Field[4].DistMin = 0.01; Field[4].DistMax = 0.6;
Field[5] = Min; Field[5].FieldsList = {2, 4};
Background Field = 5;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Physical Curve("wall") = {5, 6, 7, 8};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
