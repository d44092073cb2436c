pcsd_add_module(sampling
  SOURCES src/ess.cpp src/fps.cpp src/register.cpp
  DEPS pcsd::core)
