// Turning toward sigma_H: an inclined notch (half-length a0, at beta degrees from the x axis, which is
// sigma_H's direction) at the centre of the kgd block, in a region (2Lb x 2Hb) of breakable rock meshed
// with unstructured triangles (no mesh line anywhere the fracture could go): h_band all through it, and
// h_tip within r_tip of each notch tip, growing back to h_band over another r_tip. At h_band the path's
// first elements can only take the directions of the edges that meet at the tip, tens of degrees
// apart; the kink is measured over 0.3 a0, a dozen tip elements. The sizes are this file's own (the
// scene sets no -mesh_refine); benchmarks/turning_kgd.py varies them.
W = 3; a0 = 0.1; beta = 60; Lb = 0.7; Hb = 0.45;
h_band = 0.01; h_tip = 0.0025; r_tip = 0.04; h_far = 0.5; grow = 2.5;
c = Cos(beta * Pi / 180); s = Sin(beta * Pi / 180);
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Point(5) = {-Lb, -Hb, 0}; Point(6) = {Lb, -Hb, 0}; Point(7) = {Lb, Hb, 0}; Point(8) = {-Lb, Hb, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Line(5) = {5, 6}; Line(6) = {6, 7}; Line(7) = {7, 8}; Line(8) = {8, 5};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Plane Surface(2) = {2};
Point(9) = {-a0 * c, -a0 * s, 0}; Point(10) = {0, 0, 0}; Point(11) = {a0 * c, a0 * s, 0};
Line(9) = {9, 10}; Line(10) = {10, 11};
Curve{9, 10} In Surface{2};
// The size: h_band in the region, growing to h_far over `grow` outside it; h_tip round the tips.
Field[1] = Distance; Field[1].CurvesList = {5, 6, 7, 8}; Field[1].NumPointsPerCurve = 400;
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = h_band; Field[2].SizeMax = h_far;
Field[2].DistMin = 0; Field[2].DistMax = grow;
Field[3] = Box; Field[3].VIn = h_band; Field[3].VOut = h_far;
Field[3].XMin = -Lb; Field[3].XMax = Lb; Field[3].YMin = -Hb; Field[3].YMax = Hb;
Field[4] = Distance; Field[4].PointsList = {9, 11};
Field[5] = Threshold; Field[5].InField = 4; Field[5].SizeMin = h_tip; Field[5].SizeMax = h_far;
Field[5].DistMin = r_tip; Field[5].DistMax = 2 * r_tip;
Field[6] = Min; Field[6].FieldsList = {2, 3, 5};
Background Field = 6;
Physical Curve("notch") = {9, 10};
Physical Point("well") = {10};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
Physical Surface("band") = {2};
