pcsd_add_module(laplacian
  SOURCES src/belkin.cpp src/knn_graph.cpp src/register.cpp src/spectral_basis.cpp
  DEPS pcsd::core Spectra::Spectra pcsd::cholmod)
