pcsd_add_module(support
  SOURCES src/all_points.cpp src/forward_search.cpp src/register.cpp
  DEPS pcsd::core)
