#pragma once
/// The error hierarchy. Messages say what went wrong, where (file:line, byte offset or config key path),
/// and what would have been accepted. Library code throws; only the CLI prints.
#include <stdexcept>
#include <string>

namespace pcsd {

/// Base of every error the library throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A bad configuration: unknown key, wrong type or range, unknown registered name, bad --set.
class ConfigError : public Error {
 public:
  using Error::Error;
};

/// A bad input or output file, or a bad input value (cloud content, command-line value naming a file).
class InputError : public Error {
 public:
  using Error::Error;
};

/// A wrong command line (the CLI maps it to the same exit code as ConfigError).
class UsageError : public Error {
 public:
  using Error::Error;
};

namespace detail {
[[noreturn]] void throw_check_failure(const char* expr, const std::string& message, const char* file, int line);
}  // namespace detail

}  // namespace pcsd

/// Internal invariant: throws pcsd::Error with file:line (never aborts, so a CLI run reports it and exits 1).
#define PCSD_CHECK(cond, message)                                                         \
  do {                                                                                    \
    if (!(cond)) ::pcsd::detail::throw_check_failure(#cond, (message), __FILE__, __LINE__); \
  } while (false)
