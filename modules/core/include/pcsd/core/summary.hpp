#pragma once
/// The run summary: what a run measured about itself (σ used, group counts, time per stage, …),
/// printed by the CLI on stderr or as JSON. Library code records; it never prints.
#include <chrono>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace pcsd {

class RunSummary {
 public:
  using Value = std::variant<double, long long, std::string>;

  /// Sets (or replaces) a named figure; keys keep their first-insertion order.
  void set(const std::string& key, Value value);
  /// Adds seconds to a stage's time ("time.<stage>").
  void add_time(const std::string& stage, double seconds);
  /// Adds every entry of `other` under `prefix` (e.g. a pilot's figures as "pilot.…").
  void merge(const RunSummary& other, const std::string& prefix) {
    for (const auto& kv : other.entries_) set(prefix + kv.first, kv.second);
  }
  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }
  const Value* find(const std::string& key) const;

  /// One "key: value" per line, for stderr.
  std::string to_text() const;
  /// A flat JSON object.
  std::string to_json() const;

 private:
  std::vector<std::pair<std::string, Value>> entries_;
};

/// Times a scope into a summary (no-op without one).
class StageTimer {
 public:
  StageTimer(RunSummary* summary, std::string stage)
      : summary_(summary), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    if (summary_)
      summary_->add_time(stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  RunSummary* summary_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace pcsd
