#pragma once
namespace pcsd {
/// Adds the baseline denoisers to registry<Denoiser>() (called by pcsd::register_builtins()).
void register_baselines();
}  // namespace pcsd
