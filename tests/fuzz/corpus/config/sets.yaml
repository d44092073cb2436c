laplacian: belkin
--set
similarity.max_group=4
phase2.shrinkage.type=hard_threshold
method=mls
mls.radius=3
