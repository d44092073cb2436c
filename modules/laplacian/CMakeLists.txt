pcsd_add_module(laplacian DEPS pcsd::core)
