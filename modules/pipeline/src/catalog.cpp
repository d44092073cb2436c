#include "pcsd/pipeline/catalog.hpp"

#include "pcsd/aggregation/aggregation.hpp"
#include "pcsd/core/denoiser.hpp"
#include "pcsd/core/registry.hpp"
#include "pcsd/laplacian/laplacian.hpp"
#include "pcsd/pipeline/builtins.hpp"
#include "pcsd/sampling/seed_sampler.hpp"
#include "pcsd/shrinkage/shrinkage.hpp"
#include "pcsd/similarity/patch_matcher.hpp"
#include "pcsd/support/support.hpp"

namespace pcsd {
namespace {
template <class I>
void add_all(std::vector<CatalogEntry>& out) {
  const auto& r = registry<I>();
  for (const std::string& name : r.names()) {
    const auto& e = r.entry(name);
    out.push_back({I::stage_name, name, e.summary, e.params ? e.params() : std::vector<config::FieldDoc>{}});
  }
}
}  // namespace

std::vector<CatalogEntry> catalog() {
  register_builtins();
  std::vector<CatalogEntry> out;
  add_all<Denoiser>(out);
  add_all<SeedSampler>(out);
  add_all<PatchMatcher>(out);
  add_all<SupportEstimator>(out);
  add_all<Laplacian>(out);
  add_all<Shrinkage>(out);
  add_all<Aggregation>(out);
  return out;
}

}  // namespace pcsd
