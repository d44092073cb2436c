pcsd_add_module(shrinkage
  SOURCES src/hard_threshold.cpp src/register.cpp src/wiener.cpp
  DEPS pcsd::core)
