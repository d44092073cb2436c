base: &b {type: knn_graph, eigenvectors: 20}
laplacian: *b
seed: 7
