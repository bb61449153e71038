// shale_multistage_free with clusters 10 m apart (see shale_multistage_free_layout.geo).
S = 10;
Include "shale_multistage_free_layout.geo";
