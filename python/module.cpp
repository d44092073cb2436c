// The `pcsd` Python module: numpy arrays in and out of the library, the run configuration from a file or
// a dict, and Laplacians written in Python. Arrays the library returns are handed to numpy without a
// copy; arrays given to it are copied once, into the library's std::vector<Vector3d>.
#include "python_laplacian.hpp"

#include "pcsd/core/config.hpp"
#include "pcsd/core/error.hpp"
#include "pcsd/core/io.hpp"
#include "pcsd/core/parallel.hpp"
#include "pcsd/experiments/experiment.hpp"
#include "pcsd/metrics/evaluate.hpp"
#include "pcsd/metrics/noise.hpp"
#include "pcsd/pipeline/builtins.hpp"
#include "pcsd/pipeline/catalog.hpp"
#include "pcsd/pipeline/run_config.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <thread>

namespace py = pybind11;
using namespace pcsd;

namespace {

/// A str or os.PathLike as a path string.
std::string path_of(const py::handle& path) { return py::str(py::module_::import("os").attr("fspath")(path)); }

/// Checks an (N, 3) array of real numbers, all finite, and copies it into Points.
Points to_points(const py::handle& obj, const char* what) {
  if (!py::isinstance<py::array>(obj))
    throw InputError(std::string(what) + ": expected a numpy array of shape (N, 3), got " +
                     std::string(py::str(py::type::of(obj).attr("__name__"))));
  const auto a = py::reinterpret_borrow<py::array>(obj);
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw InputError(std::string(what) + ": expected real numbers, got dtype " + std::string(py::str(a.dtype())));
  if (a.ndim() != 2 || a.shape(1) != 3) {
    std::string shape;
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    throw InputError(std::string(what) + ": expected shape (N, 3), got (" + shape + (a.ndim() == 1 ? ",)" : ")"));
  }
  if (a.shape(0) == 0) throw InputError(std::string(what) + ": no points");
  if (a.shape(0) > static_cast<py::ssize_t>(std::numeric_limits<Index>::max()))
    throw InputError(std::string(what) + ": more than 2^32 - 1 points");
  // float64 in C order is copied as one block; any other layout or type goes through numpy's conversion.
  const auto d = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  Points p(static_cast<std::size_t>(d.shape(0)));
  std::memcpy(p.data()->data(), d.data(), sizeof(double) * 3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p[i].allFinite()) throw InputError(std::string(what) + "[" + std::to_string(i) + "]: non-finite coordinate (NaN or Inf)");
  return p;
}

/// An (N, 3) float64 array that owns `points` (no copy).
py::array_t<double> to_array(Points&& points) {
  auto* owned = new Points(std::move(points));
  const py::capsule free_when_done(owned, [](void* p) { delete static_cast<Points*>(p); });
  return py::array_t<double>({static_cast<py::ssize_t>(owned->size()), static_cast<py::ssize_t>(3)},
                             {static_cast<py::ssize_t>(sizeof(Vec3)), static_cast<py::ssize_t>(sizeof(double))},
                             owned->empty() ? nullptr : owned->data()->data(), free_when_done);
}

Mesh to_mesh(const py::handle& vertices, const py::handle& faces) {
  Mesh m;
  m.vertices = to_points(vertices, "mesh_vertices");
  if (!py::isinstance<py::array>(faces)) throw InputError("mesh_faces: expected a numpy array of shape (F, 3)");
  const auto f = py::reinterpret_borrow<py::array>(faces);
  if (f.dtype().kind() != 'i' && f.dtype().kind() != 'u')
    throw InputError("mesh_faces: expected integer vertex indices, got dtype " + std::string(py::str(f.dtype())));
  if (f.ndim() != 2 || f.shape(1) != 3 || f.shape(0) == 0) throw InputError("mesh_faces: expected shape (F, 3) with F > 0");
  const auto idx = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(f);
  for (py::ssize_t t = 0; t < idx.shape(0); ++t) {
    std::array<Index, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      const long long v = idx.at(t, k);
      if (v < 0 || v >= static_cast<long long>(m.vertices.size()))
        throw InputError("mesh_faces[" + std::to_string(t) + "]: vertex index " + std::to_string(v) + " outside 0.." +
                         std::to_string(m.vertices.size() - 1));
      tri[static_cast<std::size_t>(k)] = static_cast<Index>(v);
    }
    m.triangles.push_back(tri);
  }
  return m;
}

/// A Python value as YAML (a dict config); floats keep every digit.
YAML::Node yaml_of(const py::handle& v, const std::string& where) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) return YAML::Node(std::string(py::repr(v)));
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::hasattr(v, "__fspath__")) return YAML::Node(path_of(v));
  if (py::isinstance<py::dict>(v)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& kv : py::reinterpret_borrow<py::dict>(v)) {
      if (!py::isinstance<py::str>(kv.first)) throw ConfigError(where + ": keys must be strings");
      const std::string key = kv.first.cast<std::string>();
      n[key] = yaml_of(kv.second, where.empty() ? key : where + "." + key);
    }
    return n;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& x : v) n.push_back(yaml_of(x, where + "[]"));
    return n;
  }
  throw ConfigError((where.empty() ? std::string("config") : where) + ": a " +
                    std::string(py::str(py::type::of(v).attr("__name__"))) + " has no YAML form");
}

/// The run configuration: None (built-in defaults, as the CLI without --config), a path, or a dict.
RunConfig load_config(const py::object& config, const std::optional<std::uint64_t>& seed) {
  std::vector<std::string> assignments;
  if (seed) assignments.push_back("seed=" + std::to_string(*seed));  // as the CLI's --seed
  if (config.is_none()) return RunConfig::load("", assignments);
  if (py::isinstance<py::dict>(config)) {
    const YAML::Node root = yaml_of(config, "");
    return RunConfig::resolve(config::load_map(root, assignments));
  }
  if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
    return RunConfig::load(path_of(config), assignments);
  }
  throw ConfigError("config: expected None, a dict or the path of a YAML file, got " +
                    std::string(py::str(py::type::of(config).attr("__name__"))));
}

int thread_count(const std::optional<int>& threads) {
  if (!threads) return default_thread_count();
  if (*threads < 1 || *threads > 4096) throw UsageError("threads: must be 1 to 4096, got " + std::to_string(*threads));
  return *threads;
}

py::object summary_dict(const RunSummary& s) { return py::module_::import("json").attr("loads")(s.to_json()); }

}  // namespace

PYBIND11_MODULE(pcsd, m) {
  m.doc() = "Patch-collaborative spectral point-cloud denoising (Rosman, Dubrovina, Kimmel 2013)";
  m.attr("__version__") = PCSD_VERSION;
  register_builtins();  // before any plug-in, so a plug-in can never take a built-in's name

  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<ConfigError> config_error(m, "ConfigError", error.ptr());
  static py::exception<InputError> input_error(m, "InputError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const ConfigError& e) {
      config_error(e.what());
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const Error& e) {
      error(e.what());
    }
  });

  m.def(
      "denoise",
      [](const py::object& points, const py::object& config, std::optional<int> threads, std::optional<std::uint64_t> seed) {
        const RunConfig cfg = load_config(config, seed);
        const int n_threads = thread_count(threads);
        Cloud cloud{to_points(points, "points"), {}};
        RunSummary summary;
        summary.set("points", static_cast<long long>(cloud.size()));
        summary.set("method", cfg.method);
        summary.set("threads", static_cast<long long>(n_threads));
        // Ctrl-C: Python runs signal handlers on its main thread only, so the calling thread (which also
        // works on groups) looks for a pending signal as it finishes groups, at most every 0.1 s; the
        // KeyboardInterrupt it raises stops the run (parallel_for starts no new work after an error).
        const auto caller = std::this_thread::get_id();
        auto last_check = std::chrono::steady_clock::now();
        auto on_progress = [caller, &last_check](const std::string&, std::size_t, std::size_t) {
          if (std::this_thread::get_id() != caller) return;
          const auto now = std::chrono::steady_clock::now();
          if (now - last_check < std::chrono::milliseconds(100)) return;
          last_check = now;
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        };
        Points out;
        {
          py::gil_scoped_release release;  // a Python Laplacian takes it back per call
          out = pcsd::denoise(cfg, cloud, n_threads, &summary, {}, on_progress);
        }
        return py::make_tuple(to_array(std::move(out)), summary_dict(summary));
      },
      py::arg("points"), py::arg("config") = py::none(), py::arg("threads") = py::none(), py::arg("seed") = py::none(),
      R"(Denoises an (N, 3) array; returns (points, summary).

config: None (the built-in defaults, which are configs/default.yaml's), the path of a YAML file, or a
dict with the same sections (`extends:` in a dict is relative to the working directory).
threads: worker threads (default: all cores); the result does not depend on it.
seed: overrides the config's `seed`, as the CLI's --seed does.
The same input, config and seed give the same points as `pcsd denoise`, bit for bit.)");

  m.def(
      "noise",
      [](const py::object& points, double sigma, std::uint64_t seed, bool relative) {
        if (!(sigma > 0.0) || !std::isfinite(sigma)) throw UsageError("sigma: must be a positive number");
        const Points p = to_points(points, "points");
        const double s = relative ? sigma * BoundingBox::of(p).largest_side() : sigma;
        return to_array(add_gaussian_noise(p, s, seed));
      },
      py::arg("points"), py::arg("sigma"), py::arg("seed") = 0, py::arg("relative") = false,
      "Adds i.i.d. Gaussian noise of std sigma to every coordinate (relative: sigma × the largest bounding-box "
      "side), as `pcsd noise` does.");

  m.def(
      "evaluate",
      [](const py::object& points, const py::object& vertices, const py::object& faces, bool align, bool per_point,
         std::optional<int> threads) {
        const Points p = to_points(points, "points");
        const Mesh mesh = to_mesh(vertices, faces);
        EvalOptions options;
        options.align = align;
        options.keep_distances = per_point;
        options.threads = thread_count(threads);
        ErrorReport r;
        {
          py::gil_scoped_release release;
          r = evaluate(p, mesh, options);
        }
        py::dict d;
        visit_figures(r, [&d](const char* name, const auto& value) { d[name] = value; });
        if (per_point) d["squared"] = py::array_t<double>(static_cast<py::ssize_t>(r.squared.size()), r.squared.data());
        return d;
      },
      py::arg("points"), py::arg("mesh_vertices"), py::arg("mesh_faces"), py::arg("align") = false,
      py::arg("per_point") = false, py::arg("threads") = py::none(),
      "Error figures of points against a triangle mesh, as `pcsd eval` prints (align: after the rigid motion "
      "of eq. 11); per_point adds 'squared', every point's squared distance to the surface.");

  m.def(
      "sample",
      [](const py::object& vertices, const py::object& faces, long long count, std::uint64_t seed) {
        if (count < 1 || count > 1000000000) throw UsageError("count: must be 1 to 1e9 points, got " + std::to_string(count));
        return to_array(sample_surface(to_mesh(vertices, faces), static_cast<std::size_t>(count), seed));
      },
      py::arg("mesh_vertices"), py::arg("mesh_faces"), py::arg("count"), py::arg("seed") = 0,
      "count points uniformly by area on a triangle mesh, as `pcsd sample` does.");

  m.def(
      "read",
      [](const py::object& path) {
        Cloud c = io::read_cloud(path_of(path));
        return to_array(std::move(c.points));
      },
      py::arg("path"), "The points of a .ply, .xyz, .pwn or .off file, as an (N, 3) array.");

  m.def(
      "read_mesh",
      [](const py::object& path) {
        Mesh mesh = io::read_mesh(path_of(path));
        py::array_t<std::int64_t> faces({static_cast<py::ssize_t>(mesh.triangles.size()), static_cast<py::ssize_t>(3)});
        auto f = faces.mutable_unchecked<2>();
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
          for (int k = 0; k < 3; ++k) f(static_cast<py::ssize_t>(t), k) = mesh.triangles[t][static_cast<std::size_t>(k)];
        return py::make_tuple(to_array(std::move(mesh.vertices)), faces);
      },
      py::arg("path"), "A mesh (.off, or .ply with faces) as (vertices (V, 3), faces (F, 3)); polygons are fan-triangulated.");

  m.def(
      "write",
      [](const py::object& path, const py::object& points) {
        Cloud c{to_points(points, "points"), {}};
        io::write_cloud(path_of(path), c);
      },
      py::arg("path"), py::arg("points"),
      "Writes points as .ply (binary float64), .xyz or .off; the file is complete or not written.");

  m.def(
      "registry",
      [] {
        py::dict d;
        for (const CatalogEntry& e : catalog()) {
          if (!d.contains(e.stage)) d[py::str(e.stage)] = py::list();
          d[py::str(e.stage)].cast<py::list>().append(e.name);
        }
        return d;
      },
      "Every registered name of every stage: {stage: [names]}, Python plug-ins included.");

  m.def(
      "resolved_config",
      [](const py::object& config, std::optional<std::uint64_t> seed) {
        return config::emit(load_config(config, seed).to_yaml());
      },
      py::arg("config") = py::none(), py::arg("seed") = py::none(),
      "The configuration a denoise() call would run, every default filled in, as YAML text.");

  m.def(
      "run_experiment",
      [](const py::object& spec, const py::object& output, std::optional<int> threads, bool quiet, bool plan) {
        experiments::ExperimentOptions options;
        options.output = path_of(output);
        options.threads = thread_count(threads);
        options.quiet = quiet;
        options.plan_only = plan;
        const std::string file = path_of(spec);
        std::size_t runs = 0;
        {
          py::gil_scoped_release release;  // Python Laplacians named by the experiment take it back
          runs = experiments::run_experiment(file, options);
        }
        // The folder's tables as lists of dicts, numbers as numbers (the files stay the record).
        const py::object reader = py::module_::import("csv").attr("DictReader");
        const py::object builtins = py::module_::import("builtins");
        const py::object exists = py::module_::import("os").attr("path").attr("exists");
        auto table = [&](const char* name) {
          py::list rows;
          const std::string path = options.output + "/" + name;
          if (plan || !exists(path).cast<bool>()) return rows;
          const py::object f = builtins.attr("open")(path, "r", py::arg("newline") = "");
          for (const py::handle row : reader(f)) {
            py::dict d;
            for (const auto& kv : row.cast<py::dict>()) {
              d[kv.first] = kv.second;
              for (const py::handle number : {py::handle(builtins.attr("int")), py::handle(builtins.attr("float"))}) {
                try {
                  d[kv.first] = number(kv.second);
                  break;
                } catch (const py::error_already_set&) {  // not that kind of number: keep the text
                }
              }
            }
            rows.append(d);
          }
          f.attr("close")();
          return rows;
        };
        py::dict d;
        d["runs_done"] = runs;
        d["folder"] = options.output;
        d["results"] = table("results.csv");
        d["summary"] = table("summary.csv");
        return d;
      },
      py::arg("spec"), py::arg("output"), py::arg("threads") = py::none(), py::arg("quiet") = true,
      py::arg("plan") = false,
      R"(Runs (or resumes) `pcsd experiment SPEC -o OUTPUT` in this process, so Laplacians registered from
Python can be named in its methods and ablation swaps. Returns {'runs_done', 'folder', 'results',
'summary'}: the last two are results.csv and summary.csv as lists of dicts. plan: validate and count only.)");

  m.attr("_laplacians") = py::dict();  // keeps registered callables alive
  m.def(
      "register_laplacian",
      [m](const std::string& name, const std::string& summary) {
        return py::cpp_function([m, name, summary](const py::object& fn) {
          py::dict keep = m.attr("_laplacians");
          python::register_python_laplacian(name, summary, fn, keep);
          return fn;
        });
      },
      py::arg("name"), py::arg("summary") = "",
      R"(Decorator: registers f(points, **params) -> L or (L, mass) as the Laplacian `name`.

points is a collaborative patch's (n, 3) array. L is a dense (n, n) array, a COO triple (rows, cols,
values) or anything with .tocoo() (a scipy.sparse matrix); it must be symmetric positive semi-definite
(S·1 = 0 for a graph Laplacian). mass, if given, is an (n,) array of positive masses (the generalised
problem S φ = λ A φ). Keyword parameters with defaults become YAML keys of the laplacian section.
Select it with config {'laplacian': {'type': name}}. Each call holds the GIL, so the pipeline's threads
take turns in it: a Python Laplacian is for trying ideas, not for speed.)");
}
