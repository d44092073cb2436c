#pragma once
/// A Laplacian written in Python: `@pcsd.register_laplacian("name")` on a callable
///   f(points: (n, 3) float64 array, **params) -> L  or  (L, mass)
/// where L is a dense (n, n) array, a COO triple (rows, cols, values), or anything with `.tocoo()`
/// (a scipy.sparse matrix, without pcsd depending on scipy), and mass an (n,) array of positive masses
/// (absent: the l2 inner product). The callable's keyword parameters, each with a bool, int, float or
/// str default, become the YAML keys of `laplacian: {type: name, ...}`, checked like any stage's.
///
/// Each call takes the GIL, so a Python Laplacian serialises the pipeline's worker threads on it.
#include "pcsd/laplacian/laplacian.hpp"

#include <pybind11/pybind11.h>

#include <string>

namespace pcsd::python {

/// Registers (or, for a name this binding registered before, replaces) `fn` under `name` in the
/// Laplacian registry. Built-in names cannot be replaced (pcsd::ConfigError). `keep_alive` holds a
/// reference to `fn` for as long as the registry may call it.
void register_python_laplacian(const std::string& name, const std::string& summary, const pybind11::object& fn,
                               pybind11::dict& keep_alive);

}  // namespace pcsd::python
