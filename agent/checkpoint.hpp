// The GPT checkpoint file: a small container around the torch archive of the weights (and, for
// training checkpoints, the optimizer and RNG state). Torch-free: the payload is opaque bytes.
//
// Checkpoint file:
//   8 bytes  magic "BEVGPTCK"
//   u32      format version
//   u64 + n  config as JSON
//   i64      optimizer step
//   u64 + n  torch archive: param_names, params, [optimizer], rng_cpu, [rng_cuda]
//   16 bytes FNV-1a 64 (hex) of everything before it
// Integers are little-endian (the only byte order bevsim runs on).
#pragma once

#include <cstdint>
#include <string>

#include "agent/gpt.hpp"

namespace bevsim::agent {

inline constexpr std::uint32_t kCheckpointFormatVersion = 1;

struct CheckpointFile {
  GptConfig config;
  std::int64_t step = 0;
  std::string payload;  // the torch archive
  std::string file_hash;  // fnv1a_hex of the whole file, as file_hash(path) gives it
};

// Reads and checks a checkpoint (magic, version, checksum, config); throws bevsim::Error naming
// `path` and what is wrong.
CheckpointFile read_checkpoint_file(const std::string& path);

// Writes a checkpoint atomically (temporary file, then rename).
void write_checkpoint_file(const std::string& path, const GptConfig& config, std::int64_t step,
                           const std::string& payload);

}  // namespace bevsim::agent
