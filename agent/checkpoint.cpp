// The checkpoint container of agent/checkpoint.hpp.
#include "agent/checkpoint.hpp"

#include <cstring>

#include "sim/world/error.hpp"
#include "sim/world/io.hpp"

namespace bevsim::agent {
namespace {

constexpr char kMagic[8] = {'B', 'E', 'V', 'G', 'P', 'T', 'C', 'K'};
constexpr std::uint32_t kFormatVersion = kCheckpointFormatVersion;

template <typename T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}


class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}
  template <typename T>
  T get(const char* what) {
    T value;
    std::memcpy(&value, take(sizeof(T), what), sizeof(T));
    return value;
  }
  std::string get_string(const char* what) {
    const auto n = get<std::uint64_t>(what);
    const char* p = take(n, what);
    return std::string(p, n);
  }
  const char* take(std::uint64_t n, const char* what) {
    if (n > bytes_.size() - pos_)
      throw Error(path_ + ": truncated checkpoint (file ends inside the " + what + ")");
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::size_t pos() const { return pos_; }

 private:
  const std::string& bytes_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

}  // namespace

CheckpointFile read_checkpoint_file(const std::string& path) {
  const std::string bytes = read_regular_file(path, "checkpoint");
  Reader r(bytes, path);
  if (bytes.size() < sizeof(kMagic) || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
    throw Error(path + ": not a bevsim GPT checkpoint (bad magic number)");
  r.take(sizeof(kMagic), "magic number");
  const auto version = r.get<std::uint32_t>("format version");
  if (version != kFormatVersion)
    throw Error(path + ": checkpoint format version " + std::to_string(version) +
                " is not supported (this build reads version " + std::to_string(kFormatVersion) +
                ")");
  CheckpointFile file;
  const std::string config_json = r.get_string("config");
  file.step = r.get<std::int64_t>("step");
  file.payload = r.get_string("weights");
  const std::size_t body = r.pos();
  const std::string stored_hash(r.take(16, "checksum"), 16);
  if (r.pos() != bytes.size()) throw Error(path + ": corrupt checkpoint (trailing bytes)");
  const std::uint64_t body_hash = fnv1a(std::string_view(bytes).substr(0, body));
  if (hex16(body_hash) != stored_hash) throw Error(path + ": corrupt checkpoint (checksum mismatch)");
  file.file_hash = hex16(fnv1a(stored_hash, body_hash));  // one pass for both hashes
  file.config = gpt_config_from_json(config_json, path);
  if (file.step < 0) throw Error(path + ": corrupt checkpoint (negative step)");
  return file;
}

void write_checkpoint_file(const std::string& path, const GptConfig& config, std::int64_t step,
                           const std::string& payload) {
  std::string out(kMagic, sizeof(kMagic));
  put<std::uint32_t>(out, kFormatVersion);
  const std::string json = gpt_config_to_json(config);
  put<std::uint64_t>(out, json.size());
  out += json;
  put<std::int64_t>(out, step);
  put<std::uint64_t>(out, payload.size());
  out += payload;
  out += fnv1a_hex(out);
  write_file_atomic(path, out);
}

}  // namespace bevsim::agent
