// Ghassemi et al. (2008) leak-off problem (as in Abuaisha et al. 2015, §7.7.2.2): a 1000 m fracture from the injection
// well (x = 0) to the extraction well (x = L), in a block that reaches 6 diffusion lengths beyond
// sqrt(cD t) after six months on each side.
L = 1000;
W = 200;                      // m on each side of the fracture
Point(1) = {-W, -W, 0}; Point(2) = {L + W, -W, 0}; Point(3) = {L + W, W, 0}; Point(4) = {-W, W, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Point(5) = {0, 0, 0}; Point(6) = {L, 0, 0};
Line(5) = {5, 6};
Curve{5} In Surface{1};
Physical Curve("fracture") = {5};
Physical Point("injection") = {5};
Physical Point("extraction") = {6};
Physical Curve("outer") = {1, 2, 3, 4};
Physical Surface("rock") = {1};
