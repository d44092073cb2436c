#include "pcsd/pipeline/builtins.hpp"

#include "pcsd/baselines/register.hpp"

#include <mutex>

namespace pcsd {

void register_builtins() {
  static std::once_flag once;
  std::call_once(once, [] { register_baselines(); });
}

}  // namespace pcsd
