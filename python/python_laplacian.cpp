#include "python_laplacian.hpp"

#include "pcsd/core/config.hpp"
#include "pcsd/core/error.hpp"
#include "pcsd/core/registry.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace py = pybind11;

namespace pcsd::python {
namespace {

/// The callable's keyword parameters, as a visitable struct whose fields are known only at run time:
/// config::Reader, Writer and Describer then check and document them like any stage's Params.
struct PluginParams {
  struct Field {
    std::string name;
    char kind;  // 'b' bool, 'i' int, 'f' float, 's' str
    bool b = false;
    int i = 0;
    double f = 0.0;
    std::string s;
  };
  std::vector<Field> fields;

  template <class V>
  void visit(V& v) {
    for (Field& x : fields) {
      const char* key = x.name.c_str();
      switch (x.kind) {
        case 'b': v(key, x.b, "a keyword parameter of the Python callable"); break;
        case 'i': v(key, x.i, "a keyword parameter of the Python callable"); break;
        case 'f': v(key, x.f, "a keyword parameter of the Python callable"); break;
        default: v(key, x.s, "a keyword parameter of the Python callable"); break;
      }
    }
  }
  py::dict kwargs() const {
    py::dict d;
    for (const Field& x : fields) {
      const char* key = x.name.c_str();
      if (x.kind == 'b') d[key] = x.b;
      else if (x.kind == 'i') d[key] = x.i;
      else if (x.kind == 'f') d[key] = x.f;
      else d[key] = x.s;
    }
    return d;
  }
};

PluginParams signature_params(const std::string& name, const py::object& fn) {
  const py::object inspect = py::module_::import("inspect");
  const py::object parameters = inspect.attr("signature")(fn).attr("parameters");
  const py::object empty = inspect.attr("Parameter").attr("empty");
  PluginParams p;
  bool first = true;
  for (const py::handle item : parameters.attr("values")()) {
    const std::string pname = py::str(item.attr("name"));
    const int kind = item.attr("kind").cast<int>();  // 2: *args, 4: **kwargs
    if (first) {  // the points
      first = false;
      if (kind == 2 || kind == 3 || kind == 4)
        throw py::type_error("register_laplacian('" + name + "'): the callable's first parameter must take the points");
      continue;
    }
    if (kind == 2 || kind == 4) continue;
    if (kind == 0)  // passed by keyword, so it cannot be positional-only
      throw py::type_error("register_laplacian('" + name + "'): parameter '" + pname + "' is positional-only");
    const py::object d = item.attr("default");
    if (d.is(empty))
      throw py::type_error("register_laplacian('" + name + "'): parameter '" + pname +
                           "' needs a default (it becomes the YAML key laplacian." + pname + ")");
    PluginParams::Field f{pname, 's', false, 0, 0.0, {}};
    if (py::isinstance<py::bool_>(d)) f.kind = 'b', f.b = d.cast<bool>();
    else if (py::isinstance<py::int_>(d)) f.kind = 'i', f.i = d.cast<int>();
    else if (py::isinstance<py::float_>(d)) f.kind = 'f', f.f = d.cast<double>();
    else if (py::isinstance<py::str>(d)) f.s = d.cast<std::string>();
    else
      throw py::type_error("register_laplacian('" + name + "'): parameter '" + pname +
                           "' has a default that is not a bool, int, float or str");
    p.fields.push_back(std::move(f));
  }
  if (first) throw py::type_error("register_laplacian('" + name + "'): the callable must take the points");
  return p;
}

/// Errors in what the callable returned are the plug-in's bugs, not a group's numerics: they are raised
/// (ValueError), never counted as a failed group.
[[noreturn]] void bad_result(const std::string& name, const std::string& what) {
  throw py::value_error("laplacian '" + name + "' returned " + what);
}

Eigen::SparseMatrix<double> to_sparse(const std::string& name, const py::object& L, Eigen::Index n) {
  std::vector<Eigen::Triplet<double>> t;
  auto check_value = [&](double v) {
    if (!std::isfinite(v)) bad_result(name, "a non-finite entry");
  };
  py::object coo = L;
  if (py::hasattr(L, "tocoo")) coo = L.attr("tocoo")();
  const bool triple = py::hasattr(coo, "row") && py::hasattr(coo, "col") && py::hasattr(coo, "data");
  if (triple || (py::isinstance<py::tuple>(L) && py::len(L) == 3)) {
    const py::object rows = triple ? py::object(coo.attr("row")) : py::object(L[py::int_(0)]);
    const py::object cols = triple ? py::object(coo.attr("col")) : py::object(L[py::int_(1)]);
    const py::object vals = triple ? py::object(coo.attr("data")) : py::object(L[py::int_(2)]);
    if (triple && py::hasattr(coo, "shape")) {
      const auto shape = coo.attr("shape").cast<std::pair<long long, long long>>();
      if (shape.first != n || shape.second != n)
        bad_result(name, "a " + std::to_string(shape.first) + "×" + std::to_string(shape.second) + " matrix for " +
                             std::to_string(n) + " points");
    }
    const auto r = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(rows);
    const auto c = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(cols);
    const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(vals);
    if (!r || !c || !v || r.ndim() != 1 || c.ndim() != 1 || v.ndim() != 1 || r.size() != c.size() || r.size() != v.size())
      bad_result(name, "a COO triple that is not three 1-D arrays of one length");
    for (py::ssize_t k = 0; k < r.size(); ++k) {
      const long long i = r.at(k), j = c.at(k);
      if (i < 0 || j < 0 || i >= n || j >= n)
        bad_result(name, "an index (" + std::to_string(i) + ", " + std::to_string(j) + ") outside " + std::to_string(n) + " points");
      check_value(v.at(k));
      t.emplace_back(static_cast<int>(i), static_cast<int>(j), v.at(k));
    }
  } else {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(L);
    if (!a || a.ndim() != 2 || a.shape(0) != n || a.shape(1) != n)
      bad_result(name, "something that is not an (n, n) array, a COO triple or a sparse matrix, for n = " + std::to_string(n));
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) {
        const double x = a.at(i, j);
        check_value(x);
        if (x != 0.0) t.emplace_back(static_cast<int>(i), static_cast<int>(j), x);
      }
  }
  Eigen::SparseMatrix<double> S(n, n);
  S.setFromTriplets(t.begin(), t.end());  // duplicates are summed, as in scipy's COO
  const Eigen::SparseMatrix<double> St = S.transpose();
  const double scale = S.nonZeros() ? Eigen::Map<const Eigen::VectorXd>(S.valuePtr(), S.nonZeros()).cwiseAbs().maxCoeff() : 0.0;
  if ((S - St).norm() > 1e-9 * std::max(scale, 1e-300) * std::sqrt(static_cast<double>(S.nonZeros() + 1)))
    bad_result(name, "a matrix that is not symmetric (the spectral basis needs S = Sᵀ)");
  return S;
}

class PythonLaplacian : public Laplacian {
 public:
  PythonLaplacian(std::string name, PyObject* fn, PluginParams params)
      : name_(std::move(name)), fn_(fn), params_(std::move(params)) {}

  LaplacianOperator build(const Eigen::Matrix3Xd& points) const override {
    py::gil_scoped_acquire gil;
    const Eigen::Index n = points.cols();
    // A copy: the callable may keep what it is given, and the patch's buffer does not outlive the call.
    py::array_t<double> xyz({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(3)});
    std::memcpy(xyz.mutable_data(), points.data(), sizeof(double) * 3 * static_cast<std::size_t>(n));
    const py::object result = py::reinterpret_borrow<py::object>(fn_)(xyz, **params_.kwargs());
    py::object L = result, mass = py::none();
    if ((py::isinstance<py::tuple>(result) || py::isinstance<py::list>(result)) && py::len(result) == 2) {
      L = result[py::int_(0)];
      mass = result[py::int_(1)];
    }
    LaplacianOperator op;
    op.stiffness = to_sparse(name_, L, n);
    if (!mass.is_none()) {
      const auto m = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(mass);
      if (!m || m.ndim() != 1 || m.shape(0) != n) bad_result(name_, "a mass that is not an (n,) array, for n = " + std::to_string(n));
      op.mass.resize(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        op.mass(i) = m.at(i);
        if (!(op.mass(i) > 0.0) || !std::isfinite(op.mass(i))) bad_result(name_, "a mass that is not positive and finite");
      }
    }
    return op;
  }

 private:
  std::string name_;
  PyObject* fn_;  // kept alive by the module's registry of plug-ins (keep_alive)
  PluginParams params_;
};

/// `defaults` with a section's values read over them, strictly (unknown keys and wrong types refused).
PluginParams read_params(PluginParams p, const config::Section& s, const std::vector<const char*>& extra = {}) {
  config::Reader r(s);
  for (const char* key : extra) r.accept(key);
  p.visit(r);
  r.finish();
  return p;
}

}  // namespace

void register_python_laplacian(const std::string& name, const std::string& summary, const py::object& fn,
                               py::dict& keep_alive) {
  if (!PyCallable_Check(fn.ptr())) throw py::type_error("register_laplacian('" + name + "'): not a callable");
  if (name.empty()) throw ConfigError("register_laplacian: the name is empty");
  PluginParams params = signature_params(name, fn);
  auto& reg = registry<Laplacian>();
  // A name in keep_alive is a plug-in registered here before: re-running a notebook cell replaces it.
  if (keep_alive.contains(name)) reg.remove(name);
  PyObject* raw = fn.ptr();
  Registry<Laplacian>::Entry e;
  e.name = name;
  e.summary = summary.empty() ? "a Laplacian written in Python" : summary;
  e.resolve = [params](const config::Section& s, const std::vector<const char*>& extra) {
    return config::to_yaml(read_params(params, s, extra));
  };
  e.create = [name, raw, params](const config::Section& s) -> std::unique_ptr<Laplacian> {
    return std::make_unique<PythonLaplacian>(name, raw, read_params(params, s));
  };
  e.params = [params] { return config::describe(params); };
  reg.add(std::move(e));  // a built-in name throws ConfigError here
  keep_alive[py::str(name)] = fn;
}

}  // namespace pcsd::python
