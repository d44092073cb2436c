pcsd_add_module(pipeline
  SOURCES src/builtins.cpp src/catalog.cpp src/coefficient_noise.cpp src/collaborative.cpp src/collaborative_config.cpp src/patch_descriptor.cpp src/run_config.cpp src/sigma_check.cpp src/tiled.cpp
  DEPS pcsd::core pcsd::sampling pcsd::similarity pcsd::laplacian pcsd::shrinkage pcsd::aggregation pcsd::support pcsd::baselines)
