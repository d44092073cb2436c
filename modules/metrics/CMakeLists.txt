pcsd_add_module(metrics
  SOURCES src/evaluate.cpp src/mesh_distance.cpp src/noise.cpp
  DEPS pcsd::core)
