#include "pcsd/pipeline/builtins.hpp"

#include "pcsd/aggregation/register.hpp"
#include "pcsd/baselines/register.hpp"
#include "pcsd/laplacian/register.hpp"
#include "pcsd/pipeline/collaborative.hpp"
#include "pcsd/sampling/register.hpp"
#include "pcsd/shrinkage/register.hpp"
#include "pcsd/similarity/register.hpp"
#include "pcsd/support/register.hpp"

#include <mutex>

namespace pcsd {

void register_builtins() {
  static std::once_flag once;
  std::call_once(once, [] {
    register_samplers();
    register_matchers();
    register_laplacians();
    register_shrinkages();
    register_aggregations();
    register_supports();
    register_baselines();
    CollaborativeDenoiser::register_denoiser();
  });
}

}  // namespace pcsd
