// libFuzzer target: the config loader. The input is a YAML file's text; lines after a line "--set" are
// `--set key.path=value` assignments. Loading, resolving every section, building the denoiser and
// printing the resolved config must succeed or throw ConfigError; anything else is a bug.
#include "pcsd/core/error.hpp"
#include "pcsd/pipeline/run_config.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string text = input;
  std::vector<std::string> sets;
  if (const auto marker = input.find("\n--set\n"); marker != std::string::npos) {
    text = input.substr(0, marker);
    for (std::size_t start = marker + 7; start < input.size();) {
      const auto end = std::min(input.find('\n', start), input.size());
      sets.push_back(input.substr(start, end - start));
      start = end + 1;
    }
  }
  // The loader reads files (relative `extends:` resolve against the file's folder).
  static const std::string path = "/tmp/pcsd-fuzz-config-" + std::to_string(::getpid()) + ".yaml";
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  } else {
    return 0;
  }
  try {
    const pcsd::RunConfig config = pcsd::RunConfig::load(path, sets);
    (void)pcsd::config::emit(config.to_yaml());
    (void)config.make_denoiser();
  } catch (const pcsd::ConfigError&) {
  }
  return 0;
}
