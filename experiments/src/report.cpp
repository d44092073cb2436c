#include "experiment_internal.hpp"

#include "pcsd/core/io.hpp"
#include "pcsd/metrics/evaluate.hpp"
#include "pcsd/metrics/mesh_distance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>

namespace pcsd::experiments {
namespace fs = std::filesystem;
namespace {

/// Mean and spread over seeds of one (model, kind, level, method, variant, params).
struct Stats {
  std::string model, kind, method, variant, params;
  double level = 0, sigma = 0;
  std::size_t seeds = 0;
  double mse = 0, mse_std = 0, medsq = 0, mean_distance = 0, chamfer = 0, hausdorff = 0, points_out = 0, seconds = 0;
  std::size_t points_in = 0;
  std::size_t points_out_min = 0;  ///< fewest over seeds: a method that drops points shows it even when rarely
  bool measured = false;
};

std::vector<Stats> aggregate(const std::vector<Row>& rows) {
  std::map<std::string, std::vector<const Row*>> groups;
  std::vector<std::string> order;
  for (const Row& r : rows) {
    const std::string key = Row::key_of(r.model, r.kind, r.level, 0, r.method, r.variant, r.params);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::vector<Stats> out;
  for (const std::string& key : order) {
    const auto& g = groups[key];
    Stats s;
    const Row& f = *g.front();
    s.model = f.model, s.kind = f.kind, s.method = f.method, s.variant = f.variant, s.params = f.params;
    s.level = f.level, s.sigma = f.sigma, s.points_in = f.points_in, s.seeds = g.size();
    s.measured = f.errors.points > 0;
    s.points_out_min = f.points_out;
    for (const Row* r : g) {
      s.points_out_min = std::min(s.points_out_min, r->points_out);
      s.mse += r->errors.mse, s.medsq += r->errors.medsq, s.mean_distance += r->errors.mean_distance;
      s.chamfer += r->errors.chamfer, s.hausdorff += r->errors.hausdorff;
      s.points_out += static_cast<double>(r->points_out), s.seconds += r->seconds;
    }
    const double n = static_cast<double>(g.size());
    s.mse /= n, s.medsq /= n, s.mean_distance /= n, s.chamfer /= n, s.hausdorff /= n, s.points_out /= n, s.seconds /= n;
    for (const Row* r : g) s.mse_std += (r->errors.mse - s.mse) * (r->errors.mse - s.mse);
    s.mse_std = g.size() > 1 ? std::sqrt(s.mse_std / (n - 1)) : 0.0;
    out.push_back(s);
  }
  return out;
}

/// The tuned row of a method at one case: the grid point with the lowest mean MSE, or its default.
const Stats* tuned(const std::vector<Stats>& all, const std::string& model, const std::string& kind, double level,
                   const std::string& method) {
  const Stats* best = nullptr;
  const Stats* fallback = nullptr;
  for (const Stats& s : all) {
    if (s.model != model || s.kind != kind || s.level != level || s.method != method) continue;
    if (s.variant == "default") fallback = &s;
    if (s.variant == "grid" && (!best || s.mse < best->mse)) best = &s;
  }
  return best ? best : fallback;
}
const Stats* find(const std::vector<Stats>& all, const std::string& model, const std::string& kind, double level,
                  const std::string& method, const std::string& variant) {
  for (const Stats& s : all)
    if (s.model == model && s.kind == kind && s.level == level && s.method == method && s.variant == variant) return &s;
  return nullptr;
}

std::string sci(double v) { return fmt::format("{:.3e}", v); }

std::string cell(const Stats* s) {
  if (!s || !s->measured) return "– | –";
  return sci(s->mse) + (s->seeds > 1 ? fmt::format(" ±{:.0f}%", 100.0 * s->mse_std / std::max(s->mse, 1e-300)) : "") +
         " | " + sci(s->medsq);
}

std::string file_part(std::string s) {
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return s;
}

/// The configuration that produced a stats row.
const Configuration* configuration_of(const Plan& plan, const Stats& s) {
  for (const Configuration& c : plan.configurations)
    if (c.method == s.method && c.variant == s.variant && c.params == s.params) return &c;
  return nullptr;
}

/// What the seeds say about a swap against the base: the same noisy cloud per seed, so the signs of the
/// paired differences show whether a change is real or within the seed-to-seed spread.
std::string paired_verdict(const std::map<std::string, const Row*>& by_key, const std::string& model,
                           const std::string& kind, double level, const std::string& swap,
                           const std::vector<std::uint64_t>& seeds) {
  auto row = [&](std::uint64_t seed, const std::string& method) -> const Row* {
    const auto it = by_key.find(Row::key_of(model, kind, level, seed, method, "ablation", ""));
    return it == by_key.end() ? nullptr : it->second;
  };
  int worse = 0, better = 0, n = 0;
  for (std::uint64_t seed : seeds) {
    const Row* s = row(seed, swap);
    const Row* b = row(seed, "base");
    if (!s || !b || !(s->errors.points > 0 && b->errors.points > 0)) continue;
    ++n;
    // Differences under 0.5% are last-bit noise of a chaotic pipeline, not a finding.
    if (s->errors.mse > 1.005 * b->errors.mse) ++worse;
    else if (s->errors.mse < b->errors.mse / 1.005) ++better;
  }
  if (n == 0) return "";
  const std::string all = n > 1 ? fmt::format("on all {} seeds", n) : "on its one seed";
  if (worse == n) return "the base's choice pays: the swap is worse " + all;
  if (better == n) return "the swap beats the base " + all;
  if (worse + better == 0) return "no effect: within 0.5% of the base " + all;
  return fmt::format("no consistent effect: worse on {}, better on {} of {} seeds", worse, better, n);
}

}  // namespace

void write_reports(const Plan& plan, const std::vector<LoadedModel>& models, const std::vector<Row>& rows,
                   const fs::path& dir, const ExperimentOptions& options) {
  const ExperimentSpec& spec = plan.spec;
  const std::vector<Stats> all = aggregate(rows);
  std::map<std::string, const Row*> by_key;  // ablation rows, for the paired per-seed comparison
  for (const Row& r : rows)
    if (r.variant == "ablation") by_key.emplace(r.key(), &r);
  std::vector<std::string> methods;
  for (const MethodSpec& m : spec.methods) methods.push_back(m.name);

  // summary.csv: one line per (case, configuration), plus which rows are the tuned ones.
  std::string csv = "model,kind,level,sigma,method,variant,params,tuned,seeds,mse,mse_std,medsq,mean_distance,chamfer,hausdorff,"
                    "points_in,points_out,seconds\n";
  for (const Stats& s : all) {
    const Stats* t = s.variant == "ablation" || s.method == "noisy" ? nullptr : tuned(all, s.model, s.kind, s.level, s.method);
    csv += fmt::format("{},{},{},{},{},{},\"{}\",{},{},{},{},{},{},{},{},{},{},{:.3f}\n", s.model, s.kind, s.level, s.sigma, s.method,
                       s.variant, s.params, t == &s ? 1 : 0, s.seeds, s.measured ? sci(s.mse) : "", s.measured ? sci(s.mse_std) : "",
                       s.measured ? sci(s.medsq) : "", s.measured ? sci(s.mean_distance) : "", s.measured ? sci(s.chamfer) : "",
                       s.measured ? sci(s.hausdorff) : "", s.points_in, s.points_out, s.seconds);
  }
  io::write_text((dir / "summary.csv").string(), csv);

  // Renderings: each method's tuned output (and the noisy input) at the first seed, with per-point errors.
  if (spec.render) {
    fs::create_directories(dir / "outputs");
    for (const LoadedModel& model : models)
      for (const std::string& kind : model.has_mesh ? spec.noise.kinds : std::vector<std::string>{"none"})
        for (double level : model.has_mesh ? spec.noise.levels : std::vector<double>{0.0}) {
          const Points noisy = noisy_cloud(plan, model, kind, level, spec.seeds.front(), (dir / "cache").string());
          std::vector<std::pair<std::string, const Configuration*>> what{{"noisy", nullptr}};
          for (const std::string& m : methods) {
            const Stats* t = tuned(all, model.spec.name, kind, level, m);
            if (t) what.emplace_back(m, configuration_of(plan, *t));
          }
          for (const auto& [label, cfg] : what) {
            const std::string file =
                (dir / "outputs" / fmt::format("{}__{}__{}__{}.txt", file_part(model.spec.name), kind, level, file_part(label))).string();
            if (fs::exists(file)) continue;
            Points out = noisy;
            if (cfg) run_one(*cfg, model, noisy, options.threads, &out);
            const std::vector<double> d2 = model.has_mesh ? squared_distances(out, MeshDistance(model.mesh), options.threads)
                                                          : std::vector<double>(out.size(), 0.0);
            io::write_text(file, distance_table(out, d2));
          }
        }
  }

  // results.md
  std::string md = fmt::format("# {}\n\n{}\n\nGenerated by `pcsd experiment {}`; means over {} noise seed(s) ({}); MSE is "
                               "eq. (11) (mean squared point-to-surface distance), MedSq its median. ±: std over seeds.\n\n",
                               spec.name, spec.description, plan.spec_file, spec.seeds.size(),
                               fmt::join(spec.seeds, ", "));
  // A method without a grid has only its defaults: one row, labelled so, and none in the defaults table.
  std::vector<std::string> gridded;
  for (const MethodSpec& m : spec.methods)
    if (m.grid.node.IsDefined() && !m.grid.node.IsNull()) gridded.push_back(m.name);
  auto has_grid = [&](const std::string& m) { return std::find(gridded.begin(), gridded.end(), m) != gridded.end(); };
  for (const LoadedModel& model : models) {
    if (!model.has_mesh) continue;
    for (const std::string& kind : spec.noise.kinds) {
      md += fmt::format("## {} — {} noise (levels: {})\n\n", model.spec.name, kind,
                        spec.noise.units == "relative" ? "× the largest bounding-box side" : "absolute σ");
      std::string head = "| method |", rule = "|---|";
      for (double level : spec.noise.levels) head += fmt::format(" σ={} MSE | MedSq |", level), rule += "---|---|";
      md += head + " fewest points out | s/run |\n" + rule + "---|---|\n";
      auto line = [&](const std::string& label, auto get) {
        std::string l = "| " + label + " |";
        std::size_t points = std::numeric_limits<std::size_t>::max();
        double seconds = 0;
        int n = 0;
        for (double level : spec.noise.levels) {
          const Stats* s = get(level);
          l += " " + cell(s) + " |";
          if (s) points = std::min(points, s->points_out_min), seconds += s->seconds, ++n;
        }
        l += n ? fmt::format(" {} | {:.1f} |", points, seconds / n) : " – | – |";
        return l + "\n";
      };
      md += line("noisy input", [&](double level) { return find(all, model.spec.name, kind, level, "noisy", "input"); });
      for (const std::string& m : methods)
        md += line(m + (has_grid(m) ? " (tuned)" : " (default)"),
                   [&](double level) { return tuned(all, model.spec.name, kind, level, m); });
      for (const PublishedRow& p : spec.published) {
        std::string l = "| " + p.name + " (published) |";
        for (double level : spec.noise.levels) {
          YAML::Node v;
          for (const auto& kv : p.values.node)
            if (std::abs(kv.first.as<double>() - level) < 1e-12) v = kv.second;
          l += v.IsSequence() && v.size() == 2 ? " " + sci(v[0].as<double>()) + " | " + sci(v[1].as<double>()) + " |" : " – | – |";
        }
        md += l + " | |\n";
      }
      if (!gridded.empty()) {
        md += "\nDefaults (no tuning):\n\n" + head + " fewest points out | s/run |\n" + rule + "---|---|\n";
        for (const std::string& m : methods)
          md += line(m + " (default)", [&](double level) { return find(all, model.spec.name, kind, level, m, "default"); });
      }
      // The grid and what it chose.
      std::string grids;
      for (const MethodSpec& m : spec.methods) {
        if (!m.grid.node.IsDefined() || m.grid.node.IsNull()) continue;
        YAML::Emitter e;
        e << YAML::Flow << m.grid.node;
        grids += fmt::format("- **{}**: grid `{}`; chosen:", m.name, e.c_str());
        for (double level : spec.noise.levels) {
          const Stats* t = tuned(all, model.spec.name, kind, level, m.name);
          grids += fmt::format(" σ={} → `{}`;", level, t ? t->params : "–");
        }
        grids += "\n";
      }
      if (!grids.empty()) md += "\nGrid search (lowest mean MSE over seeds, per level):\n\n" + grids;
      if (!spec.ablations.base.empty()) {
        md += "\nAblations (each row changes one stage of the base; the last column compares each noise seed's "
              "MSE with the base's on the same noisy cloud):\n\n" +
              head + " ΔMSE vs base | what it shows |\n" + rule + "---|---|\n";
        std::vector<const MethodSpec*> swaps{nullptr};
        for (const MethodSpec& s : spec.ablations.swaps) swaps.push_back(&s);
        for (const MethodSpec* swap : swaps) {
          const std::string name = swap ? swap->name : "base";
          std::string l = "| " + name + " |", delta, shows = swap ? swap->note : "the configuration every row changes";
          for (double level : spec.noise.levels) {
            const Stats* s = find(all, model.spec.name, kind, level, name, "ablation");
            const Stats* b = find(all, model.spec.name, kind, level, "base", "ablation");
            l += " " + cell(s) + " |";
            if (!(s && b && b->mse > 0)) continue;
            delta += fmt::format(" {:+.0f}%", 100.0 * (s->mse / b->mse - 1.0));
            if (!swap) continue;
            const std::string verdict = paired_verdict(by_key, model.spec.name, kind, level, name, spec.seeds);
            if (!verdict.empty())
              shows += fmt::format("{}{}{}", shows.empty() ? "" : " — ",
                                   spec.noise.levels.size() > 1 ? fmt::format("σ={}: ", level) : "", verdict);
          }
          md += l + delta + " | " + shows + " |\n";
        }
      }
      md += "\n";
    }
  }
  md += "Figures: `mse_vs_sigma_*.png` (MSE against σ per method, log scale), `ablations_*.png`, `residuals_*.png` "
        "(points coloured by their distance to the surface, as the paper's Fig. 7), `renderings_*.png` (clouds without "
        "ground truth). Every run's resolved config is in `configs/`; all rows are in `results.csv`, means in `summary.csv`.\n";
  io::write_text((dir / "results.md").string(), md);

  // Figures (matplotlib from Debian; a warning, not an error, when it is missing).
  const char* env = std::getenv("PCSD_PLOTS");
  const std::string script = env ? env : std::string(PCSD_EXPERIMENTS_DIR) + "/plots.py";
  const std::string command = "/usr/bin/python3 '" + script + "' '" + dir.string() + "'" + (options.quiet ? " > /dev/null" : "");
  if (!fs::exists(script) || std::system(command.c_str()) != 0)
    fmt::print(stderr, "pcsd: warning: figures not made ({}); results.md and the CSV files are complete\n", command);
}

}  // namespace pcsd::experiments
