#pragma once
// The harness's internals, shared by the runner and the reports.
#include "pcsd/experiments/experiment.hpp"

#include "pcsd/core/types.hpp"
#include "pcsd/metrics/evaluate.hpp"

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace pcsd::experiments {

/// One runnable configuration: a method's default, one grid point, or an ablation swap.
struct Configuration {
  std::string method;
  std::string variant;  ///< default | grid | ablation
  std::string params;   ///< the grid point ("k=v k=v"), empty otherwise
  std::string file;     ///< config file (may be empty)
  std::vector<std::string> assignments;
  YAML::Node resolved;  ///< validated before anything runs
  int same_as = -1;     ///< index of an earlier configuration with the same resolved config: reuse its rows
};

struct Plan {
  std::string spec_file;
  ExperimentSpec spec;
  std::vector<ModelSpec> models;  ///< paths resolved, names filled in
  std::vector<Configuration> configurations;
};

struct LoadedModel {
  ModelSpec spec;
  Mesh mesh;
  bool has_mesh = false;
  Points clean;
  double side = 1.0;  ///< largest bounding-box side (relative noise units)
};

/// One line of results.csv.
struct Row {
  std::string model, kind;
  double level = 0, sigma = 0;
  std::uint64_t seed = 0;
  std::string method, variant, params;
  ErrorReport errors;
  std::size_t points_in = 0, points_out = 0;
  std::string sigma_used, times;
  double seconds = 0;
  static std::string key_of(const std::string& model, const std::string& kind, double level, std::uint64_t seed,
                            const std::string& method, const std::string& variant, const std::string& params);
  std::string key() const { return key_of(model, kind, level, seed, method, variant, params); }
};

/// results.csv: read back on start (so an interrupted experiment resumes), one line appended and flushed
/// per finished run (a line cut short by a kill is ignored on the next start).
class ResultsFile {
 public:
  explicit ResultsFile(std::string path);
  bool has(const std::string& key) const { return keys_.count(key) != 0; }
  /// The row of a key, or null.
  const Row* find(const std::string& key) const;
  void append(const Row& row);
  const std::vector<Row>& rows() const { return rows_; }

 private:
  std::string path_;
  std::vector<Row> rows_;
  std::set<std::string> keys_;
};

Plan make_plan(const std::string& spec_file);
std::vector<LoadedModel> load_models(const Plan& plan);
Points noisy_cloud(const Plan& plan, const LoadedModel& model, const std::string& kind, double level, std::uint64_t seed,
                   const std::string& cache_dir);
Row run_one(const Configuration& c, const LoadedModel& model, const Points& noisy, int threads, Points* output);

/// summary.csv, results.md, the renderings' data and the PNG figures.
void write_reports(const Plan& plan, const std::vector<LoadedModel>& models, const std::vector<Row>& rows,
                   const std::filesystem::path& dir, const ExperimentOptions& options);

}  // namespace pcsd::experiments
