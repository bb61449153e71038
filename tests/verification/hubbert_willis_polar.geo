// The borehole_breakdown block for the Hubbert-Willis check with the wall refined the same all round:
// a structured ring of h = 1.5 mm from the wall to R + 2 cm whose radial edges run at every 0.86 deg of
// azimuth, so that a crack can start normal to the hoop stress wherever it is largest; unstructured
// outside, up to 8 cm far away. A wall crack must open an edge: under the wall's radial compression
// (the cavity pressure) an edge at theta from the radial direction carries the hoop tension times
// cos^2 theta less the pressure times sin^2 theta, so without radial edges the breakdown comes late.
W = 1; R = 0.1; ring = 0.02; h = 0.0015; hc = 0.08;
quarter = Ceil(0.5 * Pi * R / h);  // wall divisions per quarter
layers = Ceil(ring / h);
Point(1) = {-W, -W, 0}; Point(2) = {W, -W, 0}; Point(3) = {W, W, 0}; Point(4) = {-W, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Point(5) = {0, 0, 0};
Point(6) = {R, 0, 0}; Point(7) = {0, R, 0}; Point(8) = {-R, 0, 0}; Point(9) = {0, -R, 0};
Ro = R + ring;
Point(10) = {Ro, 0, 0}; Point(11) = {0, Ro, 0}; Point(12) = {-Ro, 0, 0}; Point(13) = {0, -Ro, 0};
Circle(5) = {6, 5, 7}; Circle(6) = {7, 5, 8}; Circle(7) = {8, 5, 9}; Circle(8) = {9, 5, 6};
Circle(9) = {10, 5, 11}; Circle(10) = {11, 5, 12}; Circle(11) = {12, 5, 13}; Circle(12) = {13, 5, 10};
Line(13) = {6, 10}; Line(14) = {7, 11}; Line(15) = {8, 12}; Line(16) = {9, 13};
Transfinite Curve {5, 6, 7, 8, 9, 10, 11, 12} = quarter + 1;
Transfinite Curve {13, 14, 15, 16} = layers + 1;
Curve Loop(2) = {13, 9, -14, -5}; Plane Surface(2) = {2};
Curve Loop(3) = {14, 10, -15, -6}; Plane Surface(3) = {3};
Curve Loop(4) = {15, 11, -16, -7}; Plane Surface(4) = {4};
Curve Loop(5) = {16, 12, -13, -8}; Plane Surface(5) = {5};
Transfinite Surface {2, 3, 4, 5} Alternate;
Curve Loop(1) = {1, 2, 3, 4}; Curve Loop(6) = {9, 10, 11, 12};
Plane Surface(1) = {1, 6};
Field[1] = Distance; Field[1].CurvesList = {9, 10, 11, 12}; Field[1].NumPointsPerCurve = 200;
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = h * (1 + ring / R); Field[2].SizeMax = hc;
Field[2].DistMin = 0.005; Field[2].DistMax = 0.4;
Background Field = 2;
Mesh.CharacteristicLengthExtendFromBoundary = 0;
Physical Curve("wall") = {5, 6, 7, 8};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1, 2, 3, 4, 5};
