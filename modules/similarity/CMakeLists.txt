pcsd_add_module(similarity
  SOURCES src/icp.cpp src/quadratic_distance.cpp src/register.cpp
  DEPS pcsd::core)
