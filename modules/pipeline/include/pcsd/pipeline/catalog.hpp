#pragma once
/// What is registered: every denoiser and every stage implementation, with their parameters.
#include "pcsd/core/config.hpp"

#include <string>
#include <vector>

namespace pcsd {

struct CatalogEntry {
  std::string stage;  ///< "denoiser", "sampling", "similarity", "support", "laplacian", "shrinkage", "aggregation"
  std::string name;
  std::string summary;
  std::vector<config::FieldDoc> params;
};

/// Every registered name of every registry (built-ins registered first).
std::vector<CatalogEntry> catalog();

}  // namespace pcsd
