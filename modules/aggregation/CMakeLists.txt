pcsd_add_module(aggregation DEPS pcsd::core)
