// Small file helpers shared by every module that writes outputs.
#pragma once

#include <string>

namespace bevsim {

// Writes `contents` to `path` atomically: a temporary file in the same folder, flushed, then
// renamed over `path`. A reader sees the old file or the new one, never a half-written file.
// Creates missing parent folders. Throws bevsim::Error naming the path on failure.
void write_file_atomic(const std::string& path, const std::string& contents);

// Reads a whole file. Throws bevsim::Error naming the path when it cannot be read.
std::string read_file(const std::string& path);

// FNV-1a 64-bit hash of bytes, as 16 lowercase hex digits. Used for content hashes of networks
// and determinism checks (not for security).
std::string fnv1a_hex(const std::string& bytes);

// SHA-256 would be nicer for provenance, but FNV-1a is enough to detect a changed file and needs
// no extra dependency.
std::string file_hash(const std::string& path);

}  // namespace bevsim
