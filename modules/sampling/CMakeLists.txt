pcsd_add_module(sampling
  SOURCES src/fps.cpp src/register.cpp
  DEPS pcsd::core)
