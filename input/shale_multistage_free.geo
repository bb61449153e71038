// shale_multistage_free with clusters 20 m apart (see shale_multistage_free_layout.geo).
S = 20;
Include "shale_multistage_free_layout.geo";
