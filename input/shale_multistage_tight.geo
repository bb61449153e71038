// shale_multistage with clusters 10 m apart (see shale_multistage_layout.geo).
S = 10;
Include "shale_multistage_layout.geo";
