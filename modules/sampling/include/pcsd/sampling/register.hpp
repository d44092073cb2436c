#pragma once
namespace pcsd {
/// Adds the built-in seed samplers to registry<SeedSampler>().
void register_samplers();
}  // namespace pcsd
