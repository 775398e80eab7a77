// libFuzzer target: the GPT checkpoint container (agent/checkpoint.hpp: read_checkpoint_file),
// which `bevsim run --policy gpt:<file>`, `train --resume` and `eval-open` read first. The
// torch archive inside (the payload) is opaque here and is not fuzzed: it is libtorch's reader.
//
// A random mutation almost never keeps the trailing checksum right, which would stop every input
// at "checksum mismatch". So each input is read twice: as it is, and with its last 16 bytes
// replaced by the checksum of the rest, which lets the fuzzer reach the config JSON behind it.
#include <cstdint>
#include <string>

#include "agent/checkpoint.hpp"
#include "sim/world/io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using bevsim::fuzz::expect_clean_errors;
  const std::string raw = bevsim::fuzz::write_input("model.pt", data, size);
  expect_clean_errors("read_checkpoint_file", [&] { bevsim::agent::read_checkpoint_file(raw); });
  if (size >= 16) {
    std::string bytes(reinterpret_cast<const char*>(data), size - 16);
    bytes += bevsim::fnv1a_hex(bytes);
    const std::string fixed = bevsim::fuzz::write_input(
        "fixed.pt", reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    expect_clean_errors("read_checkpoint_file (checksum fixed)", [&] {
      const bevsim::agent::CheckpointFile file = bevsim::agent::read_checkpoint_file(fixed);
      file.config.validate();
    });
  }
  return 0;
}
