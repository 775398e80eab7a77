// A scratch folder per test: BEVSIM_TEST_TMP/<group>/<Suite.Test>. ctest runs every test case
// as its own process, in parallel, so tests must never share scratch files.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace bevsim::test {

inline std::filesystem::path test_tmp_dir(const std::string& group) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  // Outside a test (SetUpTestSuite), one folder per process.
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name()
                                : "process-" + std::to_string(::getpid());
  const std::filesystem::path dir = std::filesystem::path(BEVSIM_TEST_TMP) / group / test;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace bevsim::test
