#pragma once
/// YAML-driven experiments: models × noise kinds × levels × seeds × methods (with parameter grids) and
/// ablations, run in-process, with results that resume after an interruption. See configs/experiments/.
#include "pcsd/core/config.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace pcsd::experiments {

struct ModelSpec {
  std::string name;   ///< row label (default: the file's stem)
  std::string mesh;   ///< reference mesh: errors are measured against it
  std::string cloud;  ///< or a point set without ground truth (real scans): renderings only
  int sample = 0;     ///< 0: the clean cloud is the mesh's vertices; N: N area-uniform surface samples
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("name", name, "label in tables and file names");
    v("mesh", mesh, "reference mesh (.off/.ply), relative to the experiment file");
    v("cloud", cloud, "a cloud without ground truth (instead of `mesh`)");
    v("sample", sample, "0: the mesh's vertices are the clean cloud; N: N area-uniform surface samples", at_least(0));
  }
};

struct NoiseSpec {
  std::vector<std::string> kinds{"gaussian"};
  std::vector<double> levels{0.01};
  std::string units = "absolute";
  double outlier_fraction = 0.01;
  std::vector<double> view{0.0, 0.0, 1.0};
  double lateral = 0.2;
  template <class V>
  void visit(V& v) {
    using namespace config;
    v("kinds", kinds, "`gaussian`, `outliers` (Gaussian plus uniform outliers), `scanner` (noise along `view`), `none`");
    v("levels", levels, "noise std per level", non_negative());
    v("units", units, "`absolute`, or `relative` to the bounding box's largest side", one_of({"absolute", "relative"}));
    v("outlier_fraction", outlier_fraction, "share of points replaced by uniform outliers", between(0.0, 1.0));
    v("view", view, "view direction of scanner noise");
    v("lateral", lateral, "scanner noise across the view direction, × the level", non_negative());
  }
};

struct MethodSpec {
  std::string name;
  std::string config;  ///< a config file (relative to the experiment file); empty = built-in defaults
  config::Raw set;     ///< {key.path: value} applied on top
  config::Raw grid;    ///< {key.path: [values]}: every combination is run; the best per level is "tuned"
  std::string note;    ///< what the row tests, one sentence (shown in the ablation table)
  template <class V>
  void visit(V& v) {
    v("name", name, "label");
    v("note", note, "what this row tests, one sentence; the ablation table adds what the seeds showed");
    v("config", config, "config file, relative to the experiment file");
    v("set", set, "{key.path: value} assignments applied to it");
    v("grid", grid, "{key.path: [values, …]}: a grid searched per noise level for the lowest mean MSE over seeds");
  }
};

struct AblationSpec {
  std::string base;
  config::Raw set;
  std::vector<MethodSpec> swaps;
  template <class V>
  void visit(V& v) {
    v("base", base, "the config every swap starts from (relative to the experiment file)");
    v("set", set, "{key.path: value} applied to the base and every swap");
    v("swaps", swaps, "single-stage changes: each a `config` (e.g. an ablation file) and/or `set`");
  }
};

struct PublishedRow {
  std::string name;
  config::Raw values;  ///< {level: [MSE, MedSq]}
  template <class V>
  void visit(V& v) {
    v("name", name, "label");
    v("values", values, "{level: [MSE, MedSq]} as published");
  }
};

struct ExperimentSpec {
  std::string name;
  std::string description;
  std::vector<ModelSpec> models;
  NoiseSpec noise;
  std::vector<std::uint64_t> seeds{1};
  std::vector<MethodSpec> methods;
  AblationSpec ablations;
  std::vector<PublishedRow> published;
  bool render = true;
  template <class V>
  void visit(V& v) {
    v("name", name, "experiment name");
    v("description", description, "what it shows");
    v("models", models, "models (meshes, or clouds without ground truth)");
    v("noise", noise, "noise kinds and levels");
    v("seeds", seeds, "noise seeds: every level is run once per seed");
    v("methods", methods, "methods compared");
    v("ablations", ablations, "a base config and its single-stage swaps");
    v("published", published, "published rows printed beside ours (e.g. the paper's Table 1)");
    v("render", render, "save each method's output at the first seed and render it (PNG)");
  }
};

struct ExperimentOptions {
  std::string output;  ///< the folder for results.csv, results.md, figures, cache
  int threads = 1;
  bool quiet = false;
  bool plan_only = false;  ///< validate everything and print the number of runs, run nothing
};

/// Runs (or resumes) an experiment; returns the number of runs done now (0 when everything was cached).
std::size_t run_experiment(const std::string& spec_file, const ExperimentOptions& options);

}  // namespace pcsd::experiments
