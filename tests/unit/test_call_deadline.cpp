// The one rule for how long a call into an agent may take (call_deadline.hpp).
#include <monocle/agent/call_deadline.hpp>

#include <gtest/gtest.h>

namespace {

using monocle::CallDeadline;
using std::chrono::milliseconds;

TEST(CallDeadline, TheCeilingUntilACallHasReturnedThenTheFloor) {
  CallDeadline runner;
  EXPECT_EQ(runner.deadline(1.0 / 30), CallDeadline::kCeiling);
  runner.record(3000.0);  // the warm-up call does not count as the slowest
  EXPECT_EQ(runner.deadline(1.0 / 30), CallDeadline::kRunnerFloor);  // 20 periods: 667 ms
  EXPECT_EQ(runner.deadline(1.0 / 15), milliseconds(1334));          // 20 periods
}

TEST(CallDeadline, TwentyPeriodsOrTwentyTimesTheSlowestCall) {
  CallDeadline runner;
  runner.record(1.0);
  runner.record(80.0);
  EXPECT_EQ(runner.deadline(1.0 / 30), milliseconds(1600));  // 20 x 80 ms
  EXPECT_EQ(runner.deadline(0.1), milliseconds(2000));       // 20 x 100 ms
  EXPECT_EQ(runner.deadline(std::nullopt), milliseconds(1600));
  runner.record(5000.0);
  EXPECT_EQ(runner.deadline(0.1), CallDeadline::kCeiling);
}

TEST(CallDeadline, InProcessWorkIsJudgedMorePatiently) {
  CallDeadline in_process(CallDeadline::kInProcessFloor);
  in_process.record(1.0);
  in_process.record(10.0);
  EXPECT_EQ(in_process.deadline(1.0 / 15), CallDeadline::kInProcessFloor);
}

TEST(CallDeadline, ARestartedCalleeWarmsUpAgain) {
  CallDeadline runner;
  runner.record(1.0);
  runner.record(100.0);
  runner.restarted();
  runner.record(9000.0);  // warm-up: not the slowest
  EXPECT_EQ(runner.deadline(0.01), milliseconds(2000));
}

}  // namespace
