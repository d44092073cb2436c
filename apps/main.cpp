// pcsd — the command line. Exit codes: 0 ok, 2 usage or config error, 3 input/output file error,
// 1 internal error. Every error is one line on stderr; an output file is complete or not written.
#include "pcsd/core/allocator.hpp"
#include "pcsd/core/io.hpp"
#include "pcsd/core/parallel.hpp"
#include "pcsd/experiments/experiment.hpp"
#include "pcsd/metrics/evaluate.hpp"
#include "pcsd/metrics/noise.hpp"
#include "pcsd/pipeline/catalog.hpp"
#include "pcsd/pipeline/run_config.hpp"

#include "progress.hpp"
#ifdef PCSD_WITH_MPI
#include "mpi.hpp"
#endif

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace pcsd;

constexpr int kExitUsage = 2;
constexpr int kExitInput = 3;
constexpr int kExitInternal = 1;

struct Options {
  std::string input, output, config_file, reference, method, save_stages, per_point;
  std::vector<std::string> sets;
  int threads = default_thread_count();
  std::uint64_t seed = 0;
  bool seed_given = false;
  bool quiet = false, json = false, align = false, relative = false, plan = false;
  double sigma = 0.0;
  long long count = 0;
  TileSettings tiles;
};

void add_config_options(CLI::App* cmd, Options& o) {
  cmd->add_option("--config", o.config_file, "YAML config file (default: built-in defaults)");
  cmd->add_option("--set", o.sets, "override a config key: --set key.path=value (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

std::vector<std::string> assignments(const Options& o) {
  std::vector<std::string> all = o.sets;
  if (!o.method.empty()) all.insert(all.begin(), "method=" + o.method);
  if (o.seed_given) all.push_back("seed=" + std::to_string(o.seed));
  return all;
}

void print_error(const std::string& message);

/// The exit code and the error line of an exception a command threw (rethrown here to be sorted).
int classify(const std::exception_ptr& error, std::string& message) {
  try {
    std::rethrow_exception(error);
  } catch (const ConfigError& e) {
    message = e.what();
    return kExitUsage;
  } catch (const UsageError& e) {
    message = e.what();
    return kExitUsage;
  } catch (const InputError& e) {
    message = e.what();
    return kExitInput;
  } catch (const std::bad_alloc&) {
    message = "out of memory";
    return kExitInternal;
  } catch (const std::exception& e) {
    message = std::string("internal error: ") + e.what();
    return kExitInternal;
  }
}

RunSummary run_summary(const Options& o, const RunConfig& config, const Cloud& cloud) {
  RunSummary summary;
  summary.set("input", o.input);
  summary.set("points", static_cast<long long>(cloud.size()));
  summary.set("method", config.method);
  summary.set("threads", static_cast<long long>(o.threads));
  return summary;
}

#ifdef PCSD_WITH_MPI
const cli::Mpi* g_mpi = nullptr;

/// Under mpirun: rank 0 reads the cloud, estimates σ and plans the tiles, and sends every other rank its
/// tiles and only the points they read; each rank runs its tiles (rank 0 with the cloud on disk meanwhile,
/// --tile-spill), rank 0 gathers the points and writes the output. A failure on any rank stops every rank, and only the lowest failing rank prints its error.
int run_denoise_ranks(const Options& o, const RunConfig& config, const cli::Mpi& mpi) {
  if (!(o.tiles.size > 0.0)) throw UsageError("mpirun: give --tile-size (each rank runs its share of the tiles)");
  const bool root = mpi.rank() == 0;
  std::string message;
  int code = 0, reporter = 0;
  auto attempt = [&](const auto& step) {
    try {
      step();
    } catch (...) {
      code = classify(std::current_exception(), message);
    }
    if (mpi.agree(code, message, reporter) == 0) return true;
    if (mpi.rank() == reporter) print_error(message);
    return false;
  };
  RunSummary summary;
  PreparedRun run;  // rank 0's
  TilePlan plan;
  std::string spill = o.tiles.spill;
  std::chrono::steady_clock::time_point start;
  if (!attempt([&] {
        if (!root) return;
        Cloud cloud = io::read_cloud(o.input);
        io::check_output_path(o.output);
        summary = run_summary(o, config, cloud);
        summary.set("ranks", static_cast<long long>(mpi.size()));
        run = prepare_run(config, std::move(cloud), o.threads, &summary);
        start = std::chrono::steady_clock::now();
        TileSettings tiles = o.tiles;
        tiles.ranks = mpi.size();
        plan = plan_tiles(*run.denoiser, run.centred, run.context, tiles);
        if (spill.empty()) spill = std::filesystem::temp_directory_path().string();
        const SpilledCloud probe(Cloud{}, spill);  // a folder that cannot take the cloud fails here
      }))
    return code;
  // The other ranks wait for their share; a failure while they wait can only stop them all.
  TileWork work;
  std::vector<Index> index;  // the cloud index of each point this rank holds
  Cloud part;
  std::unique_ptr<SpilledCloud> spilled;  // rank 0: the whole cloud, on disk while the tiles run
  try {
    StageTimer timer(root ? &summary : nullptr, "mpi.scatter");
    if (root) {
      std::size_t sent = 0;
      for (int r = 1; r < mpi.size(); ++r) {
        const TileWork theirs = plan.work(r, &index);
        mpi.send_work(r, theirs, index, run.centred);
        sent += index.size();
      }
      summary.set("mpi.points_sent", static_cast<long long>(sent));
      work = plan.work(0, &index);
      plan = TilePlan{};
    } else {
      mpi.receive_work(work, index, part);
    }
  } catch (...) {
    classify(std::current_exception(), message);
    print_error(fmt::format("rank {}: {}", mpi.rank(), message));
    mpi.abort(kExitInternal);
  }
  Points mine;  // this rank's outputs, at the places of `part`
  if (!attempt([&] {
        std::unique_ptr<Denoiser> made;
        RunContext ctx;
        if (root) {
          // Rank 0 keeps its own share like any rank, and the rest of the cloud waits on disk for finish_run
          // (here, where a full disk is an error every rank agrees on).
          part = select_points(run.centred, index);
          spilled = std::make_unique<SpilledCloud>(run.centred, spill);
          run.centred = Cloud{};
          summary.set("tiles_this_rank", static_cast<long long>(work.owned.size()));
          ctx = run.context;
        } else {
          made = config.make_denoiser();
          ctx.threads = o.threads, ctx.seed = config.seed;
        }
        mine.resize(part.size());
        run_tiles(root ? *run.denoiser : *made, work, part, ctx, mine);
      }))
    return code;
  Points out(root ? spilled->size() : 0);
  if (!attempt([&] {
        StageTimer timer(root ? &summary : nullptr, "mpi.gather");
        std::vector<Index> owned;  // the cloud index of each owned point, and its output
        Points values;
        for (const auto& own : work.owned)
          for (const Index i : own) owned.push_back(index[i]), values.push_back(mine[i]);
        mine = Points{}, part = Cloud{};
        mpi.gather(out, owned, values);
      }))
    return code;
  if (!attempt([&] {
        if (!root) return;
        summary.add_time("total", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        io::write_cloud(o.output, Cloud{finish_run(run, std::move(out), spilled.get()), {}});
      }))
    return code;
  if (!root) return 0;
  summary.set("output", o.output);
  if (o.json) fmt::print("{}", summary.to_json());
  else if (!o.quiet) fmt::print(stderr, "{}", summary.to_text());
  return 0;
}
#endif

int run_denoise(const Options& o) {
  const RunConfig config = RunConfig::load(o.config_file, assignments(o));
  if (o.tiles.size > 0.0 && !o.save_stages.empty()) throw UsageError("--save-stages: not available with --tile-size");
  if (!(o.tiles.size > 0.0) && !o.tiles.spill.empty()) throw UsageError("--tile-spill: needs --tile-size");
#ifdef PCSD_WITH_MPI
  if (g_mpi && g_mpi->size() > 1) return run_denoise_ranks(o, config, *g_mpi);
#endif
  Cloud cloud = io::read_cloud(o.input);
  io::check_output_path(o.output);
  TileSettings tiles = o.tiles;
  if (tiles.size > 0.0) {
    // The tiles stream from a temporary file; a folder that cannot take it fails now, not after σ and the plan.
    if (tiles.spill.empty()) tiles.spill = std::filesystem::temp_directory_path().string();
    const SpilledCloud probe(Cloud{}, tiles.spill);
  }
  std::function<void(const std::string&, const Points&)> on_stage;
  if (!o.save_stages.empty()) {
    io::check_output_path(o.save_stages + ".pilot.ply");
    // Each intermediate is written (atomically) as soon as it exists, so a long run's phase I survives a stop.
    on_stage = [&o](const std::string& stage, const Points& estimate) {
      io::write_cloud(o.save_stages + "." + stage + ".ply", Cloud{estimate, {}});
    };
  }
  RunSummary summary = run_summary(o, config, cloud);
  // Progress only where someone watches: a terminal, and not --quiet.
  std::unique_ptr<cli::ProgressLine> progress;
  std::function<void(const std::string&, std::size_t, std::size_t)> on_progress;
  if (!o.quiet && ::isatty(::fileno(stderr))) {
    progress = std::make_unique<cli::ProgressLine>(stderr);
    on_progress = [line = progress.get()](const std::string& stage, std::size_t done, std::size_t total) {
      line->update(stage, done, total);
    };
  }
  Points out = denoise(config, std::move(cloud), o.threads, &summary, on_stage, on_progress, tiles);
  if (progress) progress->clear();
  io::write_cloud(o.output, Cloud{std::move(out), {}});
  summary.set("output", o.output);
  if (o.json) fmt::print("{}", summary.to_json());
  else if (!o.quiet) fmt::print(stderr, "{}", summary.to_text());
  return 0;
}

int run_noise(const Options& o) {
  if (!(o.sigma > 0.0) || !std::isfinite(o.sigma)) throw UsageError("--sigma must be a positive number");
  const Cloud cloud = io::read_cloud(o.input);
  io::check_output_path(o.output);
  const double sigma = o.relative ? o.sigma * BoundingBox::of(cloud.points).largest_side() : o.sigma;
  io::write_cloud(o.output, Cloud{add_gaussian_noise(cloud.points, sigma, o.seed), {}});
  if (!o.quiet) fmt::print(stderr, "added Gaussian noise, sigma = {} (absolute), seed {}\n", sigma, o.seed);
  return 0;
}

int run_sample(const Options& o) {
  if (o.count < 1 || o.count > 1000000000) throw UsageError(fmt::format("--count must be 1 to 1e9 points, not {}", o.count));
  const Mesh mesh = io::read_mesh(o.input);
  io::check_output_path(o.output);
  io::write_cloud(o.output, Cloud{sample_surface(mesh, static_cast<std::size_t>(o.count), o.seed), {}});
  if (!o.quiet) fmt::print(stderr, "sampled {} points uniformly by area, seed {}\n", o.count, o.seed);
  return 0;
}

int run_eval(const Options& o) {
  const Mesh reference = io::read_mesh(o.reference);
  const Cloud cloud = io::read_cloud(o.input);
  if (!o.per_point.empty()) io::check_output_path(o.per_point, false);
  EvalOptions options;
  options.align = o.align;
  options.threads = o.threads;
  options.keep_distances = !o.per_point.empty();
  const ErrorReport r = evaluate(cloud.points, reference, options);
  if (!o.per_point.empty()) {
    // Residual maps: each point (after the alignment, if any) and its distance to the surface.
    Points moved(cloud.points.size());
    for (std::size_t i = 0; i < moved.size(); ++i) moved[i] = r.alignment(cloud.points[i]);
    io::write_text(o.per_point, distance_table(moved, r.squared));
  }
  if (o.json) {
    nlohmann::ordered_json j;
    visit_figures(r, [&j](const char* name, const auto& value) { j[name] = value; });
    fmt::print("{}\n", j.dump(2));
  } else {
    fmt::print("points         {}\n", r.points);
    fmt::print("mse            {:.4e}{}\n", r.mse, r.aligned ? "  (after rigid alignment, eq. 11)" : "");
    fmt::print("medsq          {:.4e}\n", r.medsq);
    fmt::print("mean_distance  {:.4e}\n", r.mean_distance);
    fmt::print("chamfer        {:.4e}  (mean of both directions' mean unsquared distance)\n", r.chamfer);
    fmt::print("hausdorff      {:.4e}\n", r.hausdorff);
  }
  return 0;
}

int run_config_show(const Options& o) {
  const RunConfig config = RunConfig::load(o.config_file, assignments(o));
  fmt::print("{}", config::emit(config.to_yaml()));
  return 0;
}

int run_experiment(const Options& o) {
  experiments::ExperimentOptions options;
  options.output = o.output;
  options.threads = o.threads;
  options.quiet = o.quiet;
  options.plan_only = o.plan;
  experiments::run_experiment(o.input, options);
  return 0;
}

int run_methods() {
  std::string stage;
  for (const CatalogEntry& e : catalog()) {
    if (e.stage != stage) {
      stage = e.stage;
      fmt::print("{}\n", stage == "denoiser" ? "denoisers (method: NAME, or pilot: {type: NAME}; baselines' keys in their NAME: section)"
                                            : "\n" + stage + " (" + stage + ": {type: NAME, …})");
    }
    fmt::print("  {:<22} {}\n", e.name, e.summary);
    for (const auto& p : e.params)
      fmt::print("      {:<30} {:<12} {}{}\n", p.key, p.value, p.doc, p.constraint.empty() ? "" : " [" + p.constraint + "]");
  }
  return 0;
}

void print_error(const std::string& message) {
  std::string line = message;
  for (char& c : line)
    if (c == '\n') c = ' ';
  fmt::print(stderr, "pcsd: error: {}\n", line);
}

int error(int code, const std::string& message) {
#ifdef PCSD_WITH_MPI
  // Under mpirun every rank reaches the same error here (same arguments, same config): rank 0 reports it.
  if (g_mpi && g_mpi->rank() != 0) return code;
#endif
  print_error(message);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  pcsd::keep_freed_memory();
#ifdef PCSD_WITH_MPI
  const cli::Mpi mpi(argc, argv);
  g_mpi = &mpi;
#endif
  Options o;
  CLI::App app{"pcsd: patch-collaborative spectral point-cloud denoising (Rosman, Dubrovina, Kimmel 2013)"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every command");

  auto* denoise = app.add_subcommand("denoise", "denoise a point cloud");
  denoise->add_option("input", o.input, "input cloud (.ply, .xyz, .pwn, .off)")->required();
  denoise->add_option("-o,--output", o.output, "output cloud (.ply, .xyz, .off)")->required();
  add_config_options(denoise, o);
  denoise->add_option("--method", o.method, "the registered denoiser to run (sets the config key `method`; see pcsd methods)");
  denoise->add_option("--threads", o.threads, "worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  denoise->add_option("--seed", o.seed, "seed of every random choice (sets the config key `seed`)")
      ->each([&](const std::string&) { o.seed_given = true; });
  denoise->add_option("--save-stages", o.save_stages,
                      "also write each intermediate estimate to PREFIX.STAGE.ply (pcsd: pilot, phase1)");
  denoise->add_option("--tile-size", o.tiles.size,
                      "denoise in cubic tiles of this side (model units), each with a halo wide enough that the "
                      "output is that of one run (pcsd: needs sampling.block > 0)")
      ->check(CLI::PositiveNumber);
  denoise->add_option("--tile-halo", o.tiles.halo, "halo around each tile (model units; default: the method's reach)")
      ->check(CLI::PositiveNumber);
  denoise->add_option("--tile-spill", o.tiles.spill,
                      "folder for the temporary file that holds the cloud while the tiles run, one at a time, in "
                      "one process (default: $TMPDIR or /tmp; removed whatever happens)");
  denoise->add_flag("--quiet", o.quiet, "print nothing on success");
  denoise->add_flag("--json", o.json, "print the run summary as JSON on stdout");

  auto* noise = app.add_subcommand("noise", "add i.i.d. Gaussian noise to each coordinate");
  noise->add_option("input", o.input, "clean cloud or mesh (its vertices)")->required();
  noise->add_option("-o,--output", o.output, "noisy cloud")->required();
  noise->add_option("--sigma", o.sigma, "noise std (absolute units, or a fraction of the largest bounding-box side with --relative)")
      ->required();
  noise->add_flag("--relative", o.relative, "sigma is relative to the bounding box's largest side");
  noise->add_option("--seed", o.seed, "noise seed");
  noise->add_flag("--quiet", o.quiet, "print nothing on success");

  auto* sample = app.add_subcommand("sample", "sample points uniformly by area on a mesh (scale inputs for benchmarks)");
  sample->add_option("input", o.input, "mesh (.off or .ply with faces)")->required();
  sample->add_option("-o,--output", o.output, "sampled cloud")->required();
  sample->add_option("--count", o.count, "number of points")->required();
  sample->add_option("--seed", o.seed, "sampling seed");
  sample->add_flag("--quiet", o.quiet, "print nothing on success");

  auto* eval = app.add_subcommand("eval", "error of a cloud against a reference mesh");
  eval->add_option("--reference", o.reference, "reference mesh (.off or .ply with faces)")->required();
  eval->add_option("--input", o.input, "cloud to evaluate")->required();
  eval->add_flag("--align", o.align, "minimise over a rigid motion first (eq. 11)");
  eval->add_flag("--json", o.json, "print JSON");
  eval->add_option("--per-point", o.per_point, "also write every point and its distance to the surface (x y z d per line)");
  eval->add_option("--threads", o.threads, "worker threads")->check(CLI::Range(1, 4096));

  auto* experiment = app.add_subcommand("experiment", "run (or resume) a YAML experiment: tables, CSV, figures");
  experiment->add_option("spec", o.input, "experiment file (configs/experiments/*.yaml)")->required();
  experiment->add_option("-o,--output", o.output, "output folder (created; an existing one is resumed)")->required();
  experiment->add_option("--threads", o.threads, "worker threads per run")->check(CLI::Range(1, 4096));
  experiment->add_flag("--quiet", o.quiet, "no progress");
  experiment->add_flag("--plan", o.plan, "validate the experiment and print how many runs it has; run nothing");

  auto* methods = app.add_subcommand("methods", "list every registered denoiser and stage implementation with its parameters");

  auto* config_cmd = app.add_subcommand("config", "configuration tools");
  config_cmd->require_subcommand(1);
  auto* show = config_cmd->add_subcommand("show", "print the resolved configuration (defaults filled in)");
  add_config_options(show, o);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    // CLI11 reports an unknown first word as a missing subcommand; name the word instead.
    const auto known = app.get_subcommands([&](CLI::App* sub) { return argc > 1 && sub->get_name() == argv[1]; });
    if (argc > 1 && argv[1][0] != '-' && known.empty())
      return error(kExitUsage, fmt::format("unknown command '{}' (see pcsd --help)", argv[1]));
    return error(kExitUsage, std::string(e.what()) + " (see pcsd --help)");
  }

  try {
    if (denoise->parsed()) return run_denoise(o);
    if (noise->parsed()) return run_noise(o);
    if (sample->parsed()) return run_sample(o);
    if (eval->parsed()) return run_eval(o);
    if (show->parsed()) return run_config_show(o);
    if (methods->parsed()) return run_methods();
    if (experiment->parsed()) return run_experiment(o);
    return error(kExitUsage, "no command given (see pcsd --help)");
  } catch (...) {
    std::string message;
    const int code = classify(std::current_exception(), message);
    return error(code, message);
  }
}
