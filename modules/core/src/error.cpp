#include "pcsd/core/error.hpp"

#include <fmt/format.h>

namespace pcsd::detail {

void throw_check_failure(const char* expr, const std::string& message, const char* file, int line) {
  throw Error(fmt::format("internal check failed at {}:{}: {} ({})", file, line, message, expr));
}

}  // namespace pcsd::detail
