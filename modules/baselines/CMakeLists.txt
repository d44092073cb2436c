pcsd_add_module(baselines
  SOURCES src/mls.cpp src/register.cpp
  DEPS pcsd::core)
