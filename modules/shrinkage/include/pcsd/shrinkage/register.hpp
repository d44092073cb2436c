#pragma once
namespace pcsd {
/// Adds the built-in shrinkage operators to registry<Shrinkage>().
void register_shrinkages();
}  // namespace pcsd
