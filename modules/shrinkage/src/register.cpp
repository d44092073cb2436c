#include "pcsd/shrinkage/register.hpp"

#include "pcsd/core/registry.hpp"
#include "pcsd/shrinkage/hard_threshold.hpp"
#include "pcsd/shrinkage/wiener.hpp"

namespace pcsd {

void register_shrinkages() {
  registry<Shrinkage>().add<HardThreshold>("hard_threshold", "hard thresholding at λσ (eqs. 4–5)");
  registry<Shrinkage>().add<WienerShrinkage>("wiener", "Wiener filtering with a phase-I oracle (eq. 10)");
}

}  // namespace pcsd
