// Four clusters from a horizontal well in a 180 m x 180 m block, plan view, modelled as the quarter
// x, y >= 0 (the layout is symmetric about the wellbore, y = 0, and about its middle, x = 0). x runs
// along the wellbore and sigma_h; the fractures grow along y. Included by shale_multistage.geo and
// shale_multistage_tight.geo, which set S, the cluster spacing (m): the clusters of the quarter are
// at x = S/2 (inner) and 3S/2 (outer). Each is a perforation point on the wellbore with a 2 m notch and
// a path of crack elements out to 70 m. A natural fracture (12 m, 60 degrees) crosses the outer path
// at y = 15 m.
W = 90; P = 70; N = 2; Y = 15;
xi = 0.5 * S; xo = 1.5 * S;
Point(1) = {0, 0, 0}; Point(2) = {xi, 0, 0}; Point(3) = {xo, 0, 0}; Point(4) = {W, 0, 0};
Point(5) = {W, W, 0}; Point(6) = {0, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 6}; Line(6) = {6, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6};
Plane Surface(1) = {1};
Point(7) = {xi, N, 0}; Point(8) = {xi, P, 0};
Point(9) = {xo, N, 0}; Point(10) = {xo, Y, 0}; Point(11) = {xo, P, 0};
Line(7) = {2, 7}; Line(8) = {7, 8};
Line(9) = {3, 9}; Line(10) = {9, 10}; Line(11) = {10, 11};
Point(12) = {xo - 3, Y - 5.196, 0}; Point(13) = {xo + 3, Y + 5.196, 0};
Line(12) = {12, 10}; Line(13) = {10, 13};
Curve{7, 8, 9, 10, 11, 12, 13} In Surface{1};
Physical Curve("notch") = {7, 9};
Physical Curve("path") = {8, 10, 11};
Physical Curve("natural") = {12, 13};
Physical Point("perforations") = {2, 3};
Physical Curve("wellbore_plane") = {1, 2, 3};
Physical Curve("middle_plane") = {6};
Physical Curve("outer") = {4, 5};
Physical Surface("shale") = {1};
