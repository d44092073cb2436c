#pragma once
namespace pcsd {
/// Adds the built-in support estimators to registry<SupportEstimator>().
void register_supports();
}  // namespace pcsd
