#include "pcsd/core/summary.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace pcsd {

void RunSummary::set(const std::string& key, Value value) {
  for (auto& kv : entries_)
    if (kv.first == key) {
      kv.second = std::move(value);
      return;
    }
  entries_.emplace_back(key, std::move(value));
}

void RunSummary::add_time(const std::string& stage, double seconds) {
  const std::string key = "time." + stage;
  for (auto& kv : entries_)
    if (kv.first == key) {
      kv.second = std::get<double>(kv.second) + seconds;
      return;
    }
  entries_.emplace_back(key, seconds);
}

const RunSummary::Value* RunSummary::find(const std::string& key) const {
  for (const auto& kv : entries_)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

std::string RunSummary::to_text() const {
  std::size_t width = 0;
  for (const auto& kv : entries_) width = std::max(width, kv.first.size());
  std::string out;
  for (const auto& [key, value] : entries_) {
    std::string v;
    if (const auto* d = std::get_if<double>(&value)) v = fmt::format("{:.6g}", *d);
    else if (const auto* i = std::get_if<long long>(&value)) v = std::to_string(*i);
    else v = std::get<std::string>(value);
    out += fmt::format("{:<{}}  {}\n", key, width, v);
  }
  return out;
}

std::string RunSummary::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, value] : entries_) std::visit([&, k = key](const auto& v) { j[k] = v; }, value);
  return j.dump(2) + "\n";
}

}  // namespace pcsd
