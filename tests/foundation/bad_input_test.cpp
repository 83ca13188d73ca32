#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "test_util.hpp"

namespace wfsim {
namespace {

// Every row of tests/data/bad/cases.tsv: the command fails with the exit code and prints exactly
// one line containing the expected text.
TEST(BadInput, EveryCorpusFileGivesItsMessageAndExitCode) {
  const auto dir = testing::sourceDir() / "tests" / "data" / "bad";
  std::ifstream cases(dir / "cases.tsv");
  ASSERT_TRUE(cases.good());
  std::string line;
  int checked = 0;
  while (std::getline(cases, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream row(line);
    std::string command, code, expected;
    std::getline(row, command, '\t');
    std::getline(row, code, '\t');
    std::getline(row, expected);
    const auto r = testing::runWfsim(command, dir.string());
    const int exitCode = r.exitCode;
    const std::string& out = r.out;
    EXPECT_EQ(exitCode, std::stoi(code)) << command << "\n" << out;
    EXPECT_NE(out.find(expected), std::string::npos)
        << command << "\nexpected: " << expected << "\ngot: " << out;
    if (exitCode != 0) {
      EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << command << ": more than one line\n"
                                                             << out;
    }
    ++checked;
  }
  EXPECT_GE(checked, 30);
}

}  // namespace
}  // namespace wfsim
