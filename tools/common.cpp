#include "tools/common.hpp"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>

#include "agent/baselines.hpp"
#include "sim/error.hpp"

namespace bevsim::tools {

const char* policy_help() { return "expert (log replay), cv (constant velocity), idm, or gpt:<model.pt>"; }

std::unique_ptr<Policy> make_policy(const std::string& spec, const std::string& /*device*/) {
  if (spec == "expert") return std::make_unique<agent::ExpertReplayPolicy>();
  if (spec == "cv") return std::make_unique<agent::ConstantVelocityPolicy>();
  throw Error("--policy: unknown policy `" + spec + "`; expected " + policy_help());
}

namespace {
std::string command_output(const std::string& cmd) {
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    std::array<char, 256> buf{};
    while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
    ::pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}
}  // namespace

nlohmann::json provenance() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char stamp[64];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const std::string commit =
      command_output("git -C '" BEVSIM_SOURCE_DIR "' rev-parse --short=12 HEAD 2>/dev/null");
  const std::string sumo = command_output("sumo --version 2>/dev/null | head -n 1");
  return {{"bevsim_version", BEVSIM_VERSION}, {"git_commit", commit.empty() ? "unknown" : commit},
          {"host", host}, {"started_at", stamp}, {"sumo_version", sumo}};
}

nlohmann::json results_document(const std::string& suite, const std::string& policy,
                                const std::vector<ScenarioResult>& results) {
  nlohmann::json doc;
  doc["format"] = "bevsim-results-1";
  doc["suite"] = suite;
  doc["policy"] = policy;
  nlohmann::json scenarios = nlohmann::json::array();
  int failed = 0;
  for (const ScenarioResult& r : results) {
    scenarios.push_back(to_json(r));
    if (r.status != "ok") ++failed;
  }
  doc["scenarios"] = scenarios;
  doc["summary"] = {{"scenarios", results.size()}, {"failed", failed}};
  return doc;
}

}  // namespace bevsim::tools
