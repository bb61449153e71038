// shale_multistage with clusters 20 m apart (see shale_multistage_layout.geo).
S = 20;
Include "shale_multistage_layout.geo";
