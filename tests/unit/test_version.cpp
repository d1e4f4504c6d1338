// `monocle --version` through the real binary: version, commit, the agent
// ABI revisions this host accepts and the OpenCV it was built with.
#include "host_process.hpp"

#include <gtest/gtest.h>

#include <opencv2/core/version.hpp>

#include <string>

namespace {

TEST(Version, NamesVersionCommitAbiRangeAndOpenCv) {
  const monocle::test::HostRun run = monocle::test::run_host({"--version"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out.rfind("monocle ", 0), 0U) << run.out;
  EXPECT_NE(run.out.find("(commit "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("agent ABI revisions 1..4"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(std::string("OpenCV ") + CV_VERSION), std::string::npos) << run.out;
}

}  // namespace
