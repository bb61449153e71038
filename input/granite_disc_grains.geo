// The granite disc of granite_disc.geo built with the OpenCASCADE kernel, so that conforming grains
// (-mesh_grains) can be cut into it: 75 mm across with a 6 mm injection hole at its centre.
SetFactory("OpenCASCADE");
R = 0.0375; r = 0.003;
Disk(1) = {0, 0, 0, R, R};
Disk(2) = {0, 0, 0, r, r};
BooleanDifference(3) = {Surface{1}; Delete;}{Surface{2}; Delete;};
Physical Curve("rim") = {1};
Physical Curve("hole") = {2};
Physical Surface("rock") = {3};
