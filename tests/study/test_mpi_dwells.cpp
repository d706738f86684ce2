// `arisim freqresp --method sine` and `arisim rme` under mpirun
// (study/mpi_dwells.hpp): the dwells spread over 2 ranks give the printed JSON
// of --jobs 1 without MPI, byte for byte; only rank 0 prints.
#include <gtest/gtest.h>

#include <string>

#include "arisim/study/sweep.hpp"
#include "common/cli_run.hpp"

namespace {
const std::string kSrc = ARISIM_SOURCE_DIR;
const std::string kMpi =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 mpirun ";

arisim::test::CommandResult sh(const std::string& c) { return arisim::test::run_shell(c); }
std::string bin() { return "'" + arisim::test::arisim_binary() + "' "; }
}  // namespace

TEST(MpiDwells, TwoRanksGiveTheSerialJsonByteForByte) {
  if (!arisim::study::built_with_mpi() || sh("command -v mpirun").status != 0) GTEST_SKIP() << "no MPI in this build";
  const std::string fr = "freqresp " + kSrc + "/scenarios/baseline_aris.yaml --method sine --input station.accel.x "
                         "--output rack.accel.x --fmin 0.05 --fmax 2 --points 5 --periods 3 --json";
  const auto serial = sh(bin() + fr + " --jobs 1");
  ASSERT_EQ(serial.status, 0) << serial.err;
  for (const char* n : {"-n 1 ", "-n 2 --oversubscribe "}) {
    const auto r = sh(kMpi + n + bin() + fr);
    ASSERT_EQ(r.status, 0) << r.output();
    EXPECT_EQ(r.out, serial.out) << n;  // one JSON document: rank 0's alone
  }
  const std::string rme = "rme " + kSrc + "/tests/analysis/rme_fixture.yaml --bands 17 --axes xz --settle '10 s' "
                          "--fit '20 s' --small-motion-factor 2 --transition '1 mm' --json";
  const auto rs = sh(bin() + rme + " --jobs 1");
  ASSERT_EQ(rs.status, 0) << rs.err;
  const auto rm = sh(kMpi + "-n 2 --oversubscribe " + bin() + rme + " --jobs 1");
  ASSERT_EQ(rm.status, 0) << rm.output();
  EXPECT_EQ(rm.out, rs.out);
}
