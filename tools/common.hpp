// Helpers shared by the subcommands: policy construction, provenance, progress.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/policy.hpp"
#include "sim/results.hpp"
#include "sim/scenario.hpp"

namespace bevsim::tools {

// Makes a policy from its CLI name: expert | cv | idm | gpt:<model.pt>. Throws bevsim::Error
// naming the flag for an unknown name. `device` applies to gpt only.
std::unique_ptr<Policy> make_policy(const std::string& spec, const std::string& device = "cpu");
// The names accepted by make_policy, for --help.
const char* policy_help();

// Provenance for run.json and reports: bevsim version, git commit, host, start time.
nlohmann::json provenance();

// results.json: {"suite", "policy", "scenarios": [...], "summary": {...}}, deterministic.
nlohmann::json results_document(const std::string& suite, const std::string& policy,
                                const std::vector<ScenarioResult>& results);

}  // namespace bevsim::tools
