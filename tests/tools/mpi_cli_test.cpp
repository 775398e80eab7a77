// `mpirun -np 2 bevsim regress`: the suite is split across two ranks and rank 0 writes the
// merged results, byte-identical to a single-process run.
#include <gtest/gtest.h>

#include <cstdlib>

#include "sim/world/io.hpp"
#include "tests/tools/cli_support.hpp"

namespace {
using bevsim::test::run_bevsim;
using bevsim::test::test_path;

const std::string kRoot = BEVSIM_SOURCE_DIR;

#ifdef BEVSIM_WITH_MPI
TEST(Mpi, TwoRanksSplitTheSuiteAndRankZeroWritesTheMergedResults) {
  const std::string whole = test_path("mpi", "whole"), ranks = test_path("mpi", "ranks");
  ASSERT_EQ(run_bevsim("run " + kRoot + "/scenarios/suites/smoke.yaml --policy idm --out " + whole, whole + ".log"), 0);
  // Open MPI refuses root unless told, and must not look for network interfaces it cannot use.
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader "
                          "OMPI_MCA_plm=isolated OMPI_MCA_btl_vader_single_copy_mechanism=none "
                          "mpirun --oversubscribe -np 2 " + std::string(BEVSIM_BINARY) + " regress " + kRoot +
                          "/scenarios/suites/smoke.yaml --policy idm --baseline " + kRoot +
                          "/scenarios/suites/smoke.idm.baseline.json --tolerance " + kRoot +
                          "/scenarios/suites/smoke.tolerance.yaml --out " + ranks + " >" + ranks + ".log 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << bevsim::read_file(ranks + ".log");
  const std::string log = bevsim::read_file(ranks + ".log");
  EXPECT_NE(log.find("merged the results of 2 MPI ranks"), std::string::npos) << log;
  EXPECT_EQ(bevsim::read_file(ranks + "/results.json"), bevsim::read_file(whole + "/results.json"));
}
#else
TEST(Mpi, BuiltWithoutMpiRefusesToRunUnderMpirun) {
  const std::string out = test_path("mpi", "refused");
  EXPECT_EQ(run_bevsim("regress " + kRoot + "/scenarios/suites/smoke.yaml --policy idm --update-baseline --baseline " +
                           out + ".json --out " + out,
                       out + ".log"),
            0);
  setenv("OMPI_COMM_WORLD_SIZE", "2", 1);
  EXPECT_EQ(run_bevsim("regress " + kRoot + "/scenarios/suites/smoke.yaml --policy idm --baseline " + out + ".json",
                       out + ".2.log"),
            2);
  unsetenv("OMPI_COMM_WORLD_SIZE");
  EXPECT_NE(bevsim::read_file(out + ".2.log").find("built without MPI"), std::string::npos);
}
#endif

}  // namespace
