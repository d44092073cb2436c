#include "experiment_internal.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace pcsd::experiments {
namespace {

const char* const kHeader =
    "model,kind,level,sigma,seed,method,variant,params,mse,medsq,mean_distance,chamfer,hausdorff,points_in,points_out,"
    "sigma_used,seconds,times";
constexpr std::size_t kColumns = 18;

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') in_quotes = false;
      else out.back() += c;
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

}  // namespace

std::string Row::key_of(const std::string& model, const std::string& kind, double level, std::uint64_t seed,
                        const std::string& method, const std::string& variant, const std::string& params) {
  return fmt::format("{}|{}|{}|{}|{}|{}|{}", model, kind, level, seed, method, variant, params);
}

ResultsFile::ResultsFile(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    const auto f = split_csv(line);
    if (f.size() != kColumns) continue;  // a line cut short by an interruption: run it again
    try {
      Row r;
      r.model = f[0], r.kind = f[1], r.level = std::stod(f[2]), r.sigma = std::stod(f[3]), r.seed = std::stoull(f[4]);
      r.method = f[5], r.variant = f[6], r.params = f[7];
      if (!f[8].empty()) {
        r.errors.mse = std::stod(f[8]), r.errors.medsq = std::stod(f[9]), r.errors.mean_distance = std::stod(f[10]);
        r.errors.chamfer = std::stod(f[11]), r.errors.hausdorff = std::stod(f[12]);
        r.errors.points = std::stoull(f[14]);
      }
      r.points_in = std::stoull(f[13]), r.points_out = std::stoull(f[14]);
      r.sigma_used = f[15], r.seconds = std::stod(f[16]), r.times = f[17];
      if (keys_.insert(r.key()).second) rows_.push_back(r);
    } catch (const std::exception&) {
      continue;
    }
  }
  if (rows_.empty()) {
    std::ofstream out(path_, std::ios::trunc);
    out << kHeader << "\n";
    if (!out) throw InputError(path_ + ": cannot write");
  }
}

const Row* ResultsFile::find(const std::string& key) const {
  if (!has(key)) return nullptr;
  for (const Row& r : rows_)
    if (r.key() == key) return &r;
  return nullptr;
}

void ResultsFile::append(const Row& r) {
  const bool measured = r.errors.points > 0;
  const std::string line = fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3f},{}\n", quoted(r.model), r.kind, r.level, r.sigma, r.seed,
      quoted(r.method), r.variant, quoted(r.params), measured ? fmt::format("{:.6e}", r.errors.mse) : "",
      measured ? fmt::format("{:.6e}", r.errors.medsq) : "", measured ? fmt::format("{:.6e}", r.errors.mean_distance) : "",
      measured ? fmt::format("{:.6e}", r.errors.chamfer) : "", measured ? fmt::format("{:.6e}", r.errors.hausdorff) : "",
      r.points_in, r.points_out, quoted(r.sigma_used), r.seconds, quoted(r.times));
  std::ofstream out(path_, std::ios::app);
  out << line;
  out.flush();
  if (!out) throw InputError(path_ + ": cannot append a result (disk full?)");
  keys_.insert(r.key());
  rows_.push_back(r);
}

}  // namespace pcsd::experiments
