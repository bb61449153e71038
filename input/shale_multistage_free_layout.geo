// shale_multistage_layout.geo on free paths: the same quarter (x, y >= 0), clusters, notches and natural
// fracture, but no path of crack elements. A band of breakable rock (the region "band", Xb x Yb), meshed
// with unstructured triangles of one size all through (-mesh_refine band), holds both clusters and room
// for the fractures to curve either way; outside it the shale does not break. Included by
// shale_multistage_free.geo and shale_multistage_free_tight.geo, which set S, the cluster spacing (m).
W = 90; N = 2; Y = 15;
xi = 0.5 * S; xo = 1.5 * S; Xb = xo + 20; Yb = 32;
Point(1) = {0, 0, 0}; Point(2) = {xi, 0, 0}; Point(3) = {xo, 0, 0}; Point(4) = {Xb, 0, 0};
Point(5) = {W, 0, 0}; Point(6) = {W, W, 0}; Point(7) = {0, W, 0}; Point(8) = {Xb, Yb, 0}; Point(9) = {0, Yb, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 7};
Line(7) = {7, 9}; Line(8) = {9, 1}; Line(9) = {4, 8}; Line(10) = {8, 9};
Curve Loop(1) = {1, 2, 3, 9, 10, 8};
Plane Surface(1) = {1};
Curve Loop(2) = {4, 5, 6, 7, -10, -9};
Plane Surface(2) = {2};
Point(10) = {xi, N, 0}; Point(11) = {xo, N, 0};
Line(11) = {2, 10}; Line(12) = {3, 11};
Point(12) = {xo - 3, Y - 5.196, 0}; Point(13) = {xo, Y, 0}; Point(14) = {xo + 3, Y + 5.196, 0};
Line(13) = {12, 13}; Line(14) = {13, 14};
Curve{11, 12, 13, 14} In Surface{1};
Physical Curve("notch") = {11, 12};
Physical Curve("natural") = {13, 14};
Physical Point("perforations") = {2, 3};
Physical Curve("wellbore_plane") = {1, 2, 3, 4};
Physical Curve("middle_plane") = {7, 8};
Physical Curve("outer") = {5, 6};
Physical Surface("shale") = {2};
Physical Surface("band") = {1};
