#include "pcsd/laplacian/register.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/laplacian/belkin.hpp"
#include "pcsd/laplacian/knn_graph.hpp"

namespace pcsd {

void register_laplacians() {
  registry<Laplacian>().add<KnnGraphLaplacian>("knn_graph", "Gaussian-weighted symmetrised kNN graph, L = D − W");
  registry<Laplacian>().add<BelkinLaplacian>("belkin", "Belkin–Sun–Wang point-cloud Laplacian, symmetric form with masses");
}

}  // namespace pcsd
