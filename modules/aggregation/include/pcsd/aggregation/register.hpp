#pragma once
namespace pcsd {
/// Adds the built-in aggregation weights to registry<Aggregation>().
void register_aggregations();
}  // namespace pcsd
