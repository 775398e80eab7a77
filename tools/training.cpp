#include "tools/training.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "sim/world/io.hpp"
#include "tools/workers.hpp"

namespace bevsim::tools {

std::vector<agent::SampleRef> order_from(const std::vector<agent::SampleRef>& samples, std::uint64_t seed,
                                         std::int64_t step, int batch) {
  const std::int64_t steps_per_epoch = static_cast<std::int64_t>(samples.size()) / batch;
  const std::int64_t epoch = step / steps_per_epoch, offset = (step % steps_per_epoch) * batch;
  std::vector<agent::SampleRef> order = agent::shuffled(samples, seed + static_cast<std::uint64_t>(epoch));
  order.resize(static_cast<std::size_t>(steps_per_epoch * batch));
  order.erase(order.begin(), order.begin() + offset);
  return order;
}

void remove_stale_temporaries(const std::string& path, const std::string& command) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = fs::path(atomic_temporary_prefix(path)).filename().string();
  std::vector<fs::path> stale;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.empty() || pid.size() > 9 || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!process_alive(std::stoi(pid))) stale.push_back(it->path());
  }
  for (const fs::path& p : stale) {
    std::error_code rm;
    if (fs::remove(p, rm))
      std::printf("%s: removed %s, left by a killed %s\n", command.c_str(), p.string().c_str(), command.c_str());
  }
}

void truncate_curves(const std::string& csv_path, const std::string& header, std::int64_t step) {
  std::istringstream in(read_regular_file(csv_path, "the curves file"));  // a FIFO would block
  std::string line, kept = header + "\n";
  const auto fields = [](const std::string& row) { return std::count(row.begin(), row.end(), ',') + 1; };
  while (std::getline(in, line)) {
    // A row of this kind of file: as many fields as the header, and a step up to the checkpoint's
    // (garbage that a resume finds in the file is dropped, not kept under a fresh header).
    char* end = nullptr;
    const long long row_step = std::strtoll(line.c_str(), &end, 10);
    if (end != line.c_str() && *end == ',' && row_step >= 0 && row_step <= step && fields(line) == fields(header))
      kept += line + "\n";
  }
  write_file_atomic(csv_path, kept);
}

}  // namespace bevsim::tools
