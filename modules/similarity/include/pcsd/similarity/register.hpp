#pragma once
namespace pcsd {
/// Adds the built-in patch matchers to registry<PatchMatcher>().
void register_matchers();
}  // namespace pcsd
