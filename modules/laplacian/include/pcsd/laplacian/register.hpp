#pragma once
namespace pcsd {
/// Adds the built-in Laplacians to registry<Laplacian>().
void register_laplacians();
}  // namespace pcsd
