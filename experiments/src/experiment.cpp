#include "pcsd/experiments/experiment.hpp"

#include "experiment_internal.hpp"

#include "pcsd/core/io.hpp"
#include "pcsd/metrics/evaluate.hpp"
#include "pcsd/metrics/noise.hpp"
#include "pcsd/pipeline/run_config.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace pcsd::experiments {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::string resolve_path(const std::string& path, const fs::path& base) {
  if (path.empty()) return path;
  const fs::path p(path);
  if (p.is_absolute()) return path;
  const fs::path beside = base / p;
  if (fs::exists(beside)) return beside.lexically_normal().string();
  return path;  // relative to the working directory
}

/// "value" of a YAML node as text for a `key=value` assignment (flow style keeps lists and maps).
std::string as_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

/// {key.path: value} → "key.path=value" assignments.
std::vector<std::string> assignments_of(const YAML::Node& set, const std::string& where) {
  std::vector<std::string> out;
  if (!set.IsDefined() || set.IsNull()) return out;
  if (!set.IsMap()) throw ConfigError(where + ": expected {key.path: value, …}");
  for (const auto& kv : set) out.push_back(kv.first.Scalar() + "=" + as_text(kv.second));
  return out;
}

/// Every combination of a grid {key.path: [values]}, as (label, assignments) pairs, keys in the given order.
std::vector<std::pair<std::string, std::vector<std::string>>> combinations(const YAML::Node& grid, const std::string& where) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out{{"", {}}};
  if (!grid.IsDefined() || grid.IsNull()) return {};
  if (!grid.IsMap()) throw ConfigError(where + ": expected {key.path: [values, …]}");
  for (const auto& kv : grid) {
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      throw ConfigError(where + "." + kv.first.Scalar() + ": expected a non-empty list of values");
    std::vector<std::pair<std::string, std::vector<std::string>>> next;
    for (const auto& partial : out)
      for (const auto& value : kv.second) {
        auto combo = partial;
        const std::string a = kv.first.Scalar() + "=" + as_text(value);
        combo.first += (combo.first.empty() ? "" : " ") + a;
        combo.second.push_back(a);
        next.push_back(std::move(combo));
      }
    out.swap(next);
  }
  return out;
}

std::string file_part(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return s;
}

std::string hms(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02}:{:02}", s / 3600, (s / 60) % 60, s % 60) : fmt::format("{}:{:02}", s / 60, s % 60);
}

}  // namespace

// ---- spec → plan ------------------------------------------------------------------------------------------

Plan make_plan(const std::string& spec_file) {
  Plan plan;
  plan.spec_file = spec_file;
  const config::Section root = config::load(spec_file, {});
  plan.spec = config::parse<ExperimentSpec>(root);
  const ExperimentSpec& spec = plan.spec;
  const fs::path base = fs::path(spec_file).parent_path();
  if (spec.models.empty()) root.fail("models", "an experiment needs at least one model");
  if (spec.noise.levels.empty()) root.fail("noise.levels", "an experiment needs at least one level");
  if (spec.seeds.empty()) root.fail("seeds", "an experiment needs at least one seed");
  for (const auto& k : spec.noise.kinds)
    if (k != "gaussian" && k != "outliers" && k != "scanner" && k != "none")
      root.fail("noise.kinds", "unknown noise kind '" + k + "' (gaussian, outliers, scanner, none)");
  if (spec.noise.view.size() != 3) root.fail("noise.view", "expected three numbers");

  std::set<std::string> names;
  for (std::size_t m = 0; m < spec.models.size(); ++m) {
    ModelSpec model = spec.models[m];
    const std::string where = fmt::format("models[{}]", m);
    if (model.mesh.empty() == model.cloud.empty()) root.fail(where, "give exactly one of `mesh` and `cloud`");
    model.mesh = resolve_path(model.mesh, base);
    model.cloud = resolve_path(model.cloud, base);
    if (model.name.empty()) model.name = fs::path(model.mesh.empty() ? model.cloud : model.mesh).stem().string();
    if (!names.insert(model.name).second) root.fail(where, "duplicate model name '" + model.name + "'");
    plan.models.push_back(model);
  }
  // Configurations: each method's default, its grid, and the ablations.
  auto add = [&](const std::string& method, const std::string& variant, const std::string& params,
                 const std::string& cfg, std::vector<std::string> assignments, const std::string& where) {
    Configuration c{method, variant, params, resolve_path(cfg, base), std::move(assignments), YAML::Node(), -1};
    try {
      c.resolved = RunConfig::load(c.file, c.assignments).to_yaml();
    } catch (const ConfigError& e) {
      throw ConfigError(spec_file + ": " + where + " (" + method + "): " + e.what());
    }
    // A grid point that is the method's default (or any repeat) runs once; its rows are copied.
    const std::string text = config::emit(c.resolved);
    for (std::size_t k = 0; k < plan.configurations.size(); ++k)
      if (plan.configurations[k].same_as < 0 && config::emit(plan.configurations[k].resolved) == text) c.same_as = static_cast<int>(k);
    plan.configurations.push_back(std::move(c));
  };
  names.clear();
  for (std::size_t i = 0; i < spec.methods.size(); ++i) {
    const MethodSpec& m = spec.methods[i];
    const std::string where = fmt::format("methods[{}]", i);
    if (m.name.empty()) root.fail(where + ".name", "every method needs a name");
    if (!names.insert(m.name).second) root.fail(where + ".name", "duplicate method name '" + m.name + "'");
    const auto base_set = assignments_of(m.set.node, spec_file + ": " + where + ".set");
    add(m.name, "default", "", m.config, base_set, where);
    for (auto& [label, combo] : combinations(m.grid.node, spec_file + ": " + where + ".grid")) {
      auto a = base_set;
      a.insert(a.end(), combo.begin(), combo.end());
      add(m.name, "grid", label, m.config, a, where + ".grid");
    }
  }
  if (!spec.ablations.base.empty()) {
    const auto common = assignments_of(spec.ablations.set.node, spec_file + ": ablations.set");
    add("base", "ablation", "", spec.ablations.base, common, "ablations.base");
    for (std::size_t i = 0; i < spec.ablations.swaps.size(); ++i) {
      const MethodSpec& s = spec.ablations.swaps[i];
      const std::string where = fmt::format("ablations.swaps[{}]", i);
      if (s.name.empty()) root.fail(where + ".name", "every swap needs a name");
      auto a = common;
      const auto own = assignments_of(s.set.node, spec_file + ": " + where + ".set");
      a.insert(a.end(), own.begin(), own.end());
      add(s.name, "ablation", "", s.config.empty() ? spec.ablations.base : s.config, a, where);
    }
  }
  return plan;
}

// ---- data -----------------------------------------------------------------------------------------------

Points noisy_cloud(const Plan& plan, const LoadedModel& model, const std::string& kind, double level, std::uint64_t seed,
                   const std::string& cache_dir) {
  const std::string file = fmt::format("{}/{}__{}__{}__s{}.ply", cache_dir, file_part(model.spec.name), kind, level, seed);
  if (fs::exists(file)) return io::read_cloud(file).points;
  const double sigma = level * (plan.spec.noise.units == "relative" ? model.side : 1.0);
  Points p;
  if (kind == "gaussian") p = add_gaussian_noise(model.clean, sigma, seed);
  else if (kind == "outliers") p = add_outliers(model.clean, sigma, plan.spec.noise.outlier_fraction, seed);
  else if (kind == "scanner")
    p = add_view_noise(model.clean, sigma, Vec3(plan.spec.noise.view[0], plan.spec.noise.view[1], plan.spec.noise.view[2]),
                       plan.spec.noise.lateral, seed);
  else p = model.clean;
  io::write_cloud(file, Cloud{p, {}});
  return p;
}

std::vector<LoadedModel> load_models(const Plan& plan) {
  std::vector<LoadedModel> out;
  for (const ModelSpec& m : plan.models) {
    LoadedModel lm;
    lm.spec = m;
    if (!m.mesh.empty()) {
      lm.mesh = io::read_mesh(m.mesh);
      lm.has_mesh = true;
      lm.clean = m.sample > 0 ? sample_surface(lm.mesh, static_cast<std::size_t>(m.sample), 0) : lm.mesh.vertices;
    } else {
      lm.clean = io::read_cloud(m.cloud).points;
    }
    lm.side = BoundingBox::of(lm.clean).largest_side();
    out.push_back(std::move(lm));
  }
  return out;
}

// ---- running --------------------------------------------------------------------------------------------

Row run_one(const Configuration& c, const LoadedModel& model, const Points& noisy, int threads, Points* output) {
  Row r;
  r.method = c.method;
  r.variant = c.variant;
  r.params = c.params;
  r.points_in = noisy.size();
  const RunConfig cfg = RunConfig::load(c.file, c.assignments);
  RunSummary summary;
  const auto start = Clock::now();
  Points out = denoise(cfg, Cloud{noisy, {}}, threads, &summary);
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  r.points_out = out.size();
  if (const auto* s = summary.find("sigma")) r.sigma_used = std::get<std::string>(*s);
  std::string times;
  for (const auto& [key, value] : summary.entries())
    if (key.rfind("time.", 0) == 0 && std::holds_alternative<double>(value))
      times += fmt::format("{}{}={:.3f}", times.empty() ? "" : ";", key.substr(5), std::get<double>(value));
  r.times = times;
  if (model.has_mesh) r.errors = evaluate(out, model.mesh);
  if (output) *output = std::move(out);
  return r;
}

std::size_t run_experiment(const std::string& spec_file, const ExperimentOptions& options) {
  const Plan plan = make_plan(spec_file);
  const ExperimentSpec& spec = plan.spec;
  if (options.plan_only) {
    std::size_t cases = 0;
    for (const ModelSpec& m : plan.models)
      cases += m.mesh.empty() ? 1 : spec.noise.kinds.size() * spec.noise.levels.size() * spec.seeds.size();
    fmt::print("{}: {} models, {} configurations, {} runs\n", spec.name, plan.models.size(), plan.configurations.size(),
               cases * plan.configurations.size());
    return 0;
  }
  const fs::path dir(options.output);
  std::error_code ec;
  fs::create_directories(dir / "cache", ec);
  fs::create_directories(dir / "configs", ec);
  if (ec || !fs::is_directory(dir)) throw InputError(options.output + ": cannot create the output folder");
  const std::vector<LoadedModel> models = load_models(plan);

  // The resolved config of every configuration, beside the results.
  for (const Configuration& c : plan.configurations)
    io::write_text((dir / "configs" / (file_part(c.method + (c.params.empty() ? "" : "__" + c.params)) + ".yaml")).string(),
                   "# " + c.method + " (" + c.variant + (c.params.empty() ? "" : ": " + c.params) + ")\n" +
                       config::emit(c.resolved));

  ResultsFile results((dir / "results.csv").string());
  // Work list: the noisy input itself ("noisy"), then every configuration, for every case.
  struct Task {
    std::size_t model;
    std::string kind;
    double level;
    std::uint64_t seed;
    const Configuration* config;  // null: the noisy row
  };
  std::vector<Task> tasks;
  for (std::size_t m = 0; m < models.size(); ++m)
    for (const std::string& kind : models[m].has_mesh ? spec.noise.kinds : std::vector<std::string>{"none"})
      for (double level : models[m].has_mesh ? spec.noise.levels : std::vector<double>{0.0})
        for (std::uint64_t seed : models[m].has_mesh ? spec.seeds : std::vector<std::uint64_t>{spec.seeds.front()}) {
          if (models[m].has_mesh) tasks.push_back({m, kind, level, seed, nullptr});
          for (const Configuration& c : plan.configurations) tasks.push_back({m, kind, level, seed, &c});
        }
  std::vector<const Task*> pending;
  for (const Task& t : tasks) {
    const std::string key = Row::key_of(models[t.model].spec.name, t.kind, t.level, t.seed, t.config ? t.config->method : "noisy",
                                        t.config ? t.config->variant : "input", t.config ? t.config->params : "");
    if (!results.has(key)) pending.push_back(&t);
  }
  if (!options.quiet)
    fmt::print(stderr, "experiment {}: {} runs, {} already done, {} to run\n", spec.name, tasks.size(), tasks.size() - pending.size(),
               pending.size());
  const auto start = Clock::now();
  std::size_t done = 0;
  for (const Task* t : pending) {
    const LoadedModel& model = models[t->model];
    const Points noisy = noisy_cloud(plan, model, t->kind, t->level, t->seed, (dir / "cache").string());
    Row r;
    const Configuration* same = t->config && t->config->same_as >= 0 ? &plan.configurations[static_cast<std::size_t>(t->config->same_as)] : nullptr;
    const Row* earlier = same ? results.find(Row::key_of(model.spec.name, t->kind, t->level, t->seed, same->method, same->variant, same->params))
                              : nullptr;
    if (earlier) {
      r = *earlier;
      r.method = t->config->method, r.variant = t->config->variant, r.params = t->config->params;
    } else if (t->config) {
      r = run_one(*t->config, model, noisy, options.threads, nullptr);
    } else {
      r.method = "noisy";
      r.variant = "input";
      r.points_in = r.points_out = noisy.size();
      if (model.has_mesh) r.errors = evaluate(noisy, model.mesh);
    }
    r.model = model.spec.name;
    r.kind = t->kind;
    r.level = t->level;
    r.sigma = t->level * (spec.noise.units == "relative" ? model.side : 1.0);
    r.seed = t->seed;
    results.append(r);
    ++done;
    if (!options.quiet) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
      const double eta = elapsed / static_cast<double>(done) * static_cast<double>(pending.size() - done);
      fmt::print(stderr, "[{}/{}] {} {} {} s{} {}{}: mse {:.3e} ({:.1f} s) — elapsed {}, ETA {}\n", done, pending.size(), r.model,
                 r.kind, r.level, r.seed, r.method, r.params.empty() ? "" : " (" + r.params + ")", r.errors.mse, r.seconds,
                 hms(elapsed), hms(eta));
    }
  }
  write_reports(plan, models, results.rows(), dir, options);
  return done;
}

}  // namespace pcsd::experiments
