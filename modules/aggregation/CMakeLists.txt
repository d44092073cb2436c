pcsd_add_module(aggregation
  SOURCES src/paper_weights.cpp src/register.cpp
  DEPS pcsd::core)
