// Ghassemi et al. (2008), as in Abuaisha et al. 2015, §7.7.2.2, with the rock: the half x >= 0 of a 2000 m fracture
// (injection at its centre x = 0, a symmetry line; extraction at the tip x = L) in a 3000 m x 4000 m
// block. A structured band of +-B around the fracture line resolves the pore pressure next to it
// (h along x, h/8 across at the fracture, graded by r); the rest is unstructured.
L = 1000; Xb = 1500; B = 100; X = 3000; Y = 2000;
h = 10; r = 1.14;               // the mesh level: h = 20, 10, 5 m with r = 1.3, 1.14, 1.068
nx1 = Round(L / h) + 1; nx2 = Round((Xb - L) / (2 * h)) + 1;
ny = Round(Log(1 + B * (r - 1) / (h / 8)) / Log(r)) + 1;
Point(1) = {0, 0, 0}; Point(2) = {L, 0, 0}; Point(3) = {Xb, 0, 0};
Point(4) = {0, B, 0}; Point(5) = {L, B, 0}; Point(6) = {Xb, B, 0};
Point(7) = {0, -B, 0}; Point(8) = {L, -B, 0}; Point(9) = {Xb, -B, 0};
Point(10) = {0, -Y, 0}; Point(11) = {X, -Y, 0}; Point(12) = {X, Y, 0}; Point(13) = {0, Y, 0};
Line(1) = {1, 2}; Line(2) = {2, 3};                  // the fracture, then rock on its line
Line(3) = {4, 5}; Line(4) = {5, 6}; Line(5) = {7, 8}; Line(6) = {8, 9};
Line(7) = {1, 4}; Line(8) = {2, 5}; Line(9) = {3, 6}; Line(10) = {1, 7}; Line(11) = {2, 8}; Line(12) = {3, 9};
Line(13) = {7, 10}; Line(14) = {10, 11}; Line(15) = {11, 12}; Line(16) = {12, 13}; Line(17) = {13, 4};
Transfinite Curve{1, 3, 5} = nx1; Transfinite Curve{2, 4, 6} = nx2 Using Progression 1.02;
Transfinite Curve{7, 8, 9, 10, 11, 12} = ny Using Progression r;
Curve Loop(1) = {1, 8, -3, -7}; Plane Surface(1) = {1};
Curve Loop(2) = {2, 9, -4, -8}; Plane Surface(2) = {2};
Curve Loop(3) = {-1, 10, 5, -11}; Plane Surface(3) = {3};
Curve Loop(4) = {-2, 11, 6, -12}; Plane Surface(4) = {4};
Transfinite Surface{1, 2, 3, 4};
Curve Loop(5) = {13, 14, 15, 16, 17, 3, 4, -9, 12, -6, -5}; Plane Surface(5) = {5};
Physical Curve("fracture") = {1};
Physical Point("injection") = {1};
Physical Point("extraction") = {2};
Physical Curve("symmetry") = {7, 10, 13, 17};
Physical Curve("outer") = {14, 15, 16};
Physical Surface("rock") = {1, 2, 3, 4, 5};
