pcsd_add_module(shrinkage DEPS pcsd::core)
