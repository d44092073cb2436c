pcsd_add_module(similarity DEPS pcsd::core)
