pcsd_add_module(sampling DEPS pcsd::core)
