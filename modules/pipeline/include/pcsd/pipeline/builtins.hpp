#pragma once
namespace pcsd {
/// Registers every built-in stage implementation and denoiser (idempotent, thread-safe).
void register_builtins();
}  // namespace pcsd
