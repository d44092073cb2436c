#include "pcsd/laplacian/register.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/laplacian/knn_graph.hpp"

namespace pcsd {

void register_laplacians() {
  registry<Laplacian>().add<KnnGraphLaplacian>("knn_graph", "Gaussian-weighted symmetrised kNN graph, L = D − W");
}

}  // namespace pcsd
