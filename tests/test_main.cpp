// main() of the gtest binaries: a skipped test is a failed test. GTEST_SKIP, or a failing
// SetUpTestSuite (gtest then skips its whole suite), would print "[  SKIPPED ]", which
// gtest_discover_tests tells ctest to count as skipped, so CI could go green without running
// the test. A listener adds a failure to every skipped test as it ends, before gtest's printer
// sees it (listeners get OnTestEnd in reverse order: the last appended first), so the printer
// reports it as FAILED and never prints SKIPPED.
#include <gtest/gtest.h>

namespace {
class SkipsFail : public ::testing::EmptyTestEventListener {
    void OnTestEnd(const ::testing::TestInfo& info) override {
        // The test is still the current one here, so the failure lands in its result.
        if (info.result()->Skipped()) ADD_FAILURE() << info.test_suite_name() << "." << info.name() << " was skipped: a skipped test fails";
    }
};
}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    ::testing::UnitTest::GetInstance()->listeners().Append(new SkipsFail);
    return RUN_ALL_TESTS();
}
