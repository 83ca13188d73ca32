// Issue 32, defect 1: every command that writes treats -o alike. A regular file (or a missing
// path) is replaced by a temporary renamed over it, a symbolic link is followed to its target,
// a device, a FIFO or "-" is written straight through, and anything else is refused with one line.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <vector>

#include "test_util.hpp"

namespace wfsim {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpusDir = testing::sourceDir() / "tests" / "data" / "bad";

struct Writer {
  std::string name;
  std::function<std::string(const std::string&)> args;  // the command line writing to OUT
  std::string begins;                                   // what its output starts with
  std::string suffix = "";  // what a file's name must end with (render's format is its name's)
};

bool haveFfmpeg() {
  return testing::runCommand("command -v ffmpeg").exitCode == 0;
}

std::vector<Writer> writers(const fs::path& dir) {
  // Shards for bench merge, each recording its sweep.
  const std::string sweep = "--maps " + (dir / "ok.map").string() + " --agents 2 --algos naive";
  for (int k = 1; k <= 2; ++k) {
    testing::runWfsim("bench " + sweep + " --seeds 1-2 --shard " + std::to_string(k) + "/2 -o " +
                      (dir / ("shard-" + std::to_string(k) + ".csv")).string());
  }
  std::vector<Writer> w = {
      {"generate", [](const std::string& o) { return "generate --map ok.map --agents 2 -o " + o; },
       "# wfsim generate"},
      {"plan", [](const std::string& o) { return "plan good.yaml -o " + o; }, "source:"},
      {"simulate", [](const std::string& o) { return "simulate good.yaml plan-good.yaml -o " + o; },
       "# wfsim simulate result"},
      {"executed-plan",
       [](const std::string& o) {
         return "simulate good.yaml plan-good.yaml --execution ordered --executed-plan " + o;
       },
       "source:"},
      {"view", [](const std::string& o) { return "view good.yaml plan-good.yaml -o " + o; },
       "<!DOCTYPE html>"},
      {"lifelong", [](const std::string& o) { return "lifelong lifelong-good.yaml -o " + o; },
       "source:"},
      {"render --at",
       [](const std::string& o) {
         return "render good.yaml plan-good.yaml --at 1 --size 64x48 -o " + o;
       },
       "\x89PNG", ".png"},
      {"bench", [sweep](const std::string& o) { return "bench " + sweep + " --seeds 1 -o " + o; },
       "# wfsim bench"},
      {"bench merge",
       [](const std::string& o) { return "bench merge shard-1.csv shard-2.csv -o " + o; },
       "# wfsim bench"},
  };
  if (haveFfmpeg()) {
    w.push_back({"render",
                 [](const std::string& o) {
                   return "render good.yaml plan-good.yaml --fps 4 --size 64x48 -o " + o;
                 },
                 std::string("\0\0\0", 3), ".mp4"});  // the size of the mp4's first box
  }
  return w;
}

class OutputPolicy : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* f : {"good.yaml", "ok.map", "plan-good.yaml", "lifelong-good.yaml"}) {
      fs::copy(kCorpusDir / f, dir_ / f);
    }
  }
  // `wfsim ARGS` in the folder, with its standard output alone (standard error dropped).
  testing::CliResult stdoutOf(const std::string& args) const {
    return testing::runCommand("cd '" + dir_.path().string() + "' && (" + testing::wfsimBinary() +
                               " " + args + " 2>/dev/null)");
  }
  // No ".NAME.XXXXXX" temporary left anywhere in the folder.
  int temporaries() const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_.path())) {
      const std::string f = e.path().filename().string();
      n += f.size() > 8 && f[0] == '.' && f[f.size() - 7] == '.' ? 1 : 0;
    }
    return n;
  }
  testing::TempDir dir_;
};

// A symbolic link keeps being a link; its target gets the output, whole.
TEST_F(OutputPolicy, ALinkIsFollowedToItsTarget) {
  for (const Writer& w : writers(dir_.path())) {
    fs::create_directory(dir_ / "real");
    // A file to replace; bench appends to its output, so it gets none (a dangling link).
    if (w.name != "bench") testing::writeText(dir_ / "real" / "target", "old\n");
    const std::string link = "link" + w.suffix;
    fs::create_symlink("real/target", dir_ / link);
    const auto r = testing::runWfsim(w.args(link), dir_.path().string());
    EXPECT_EQ(r.exitCode, 0) << w.name << ": " << r.out;
    EXPECT_TRUE(fs::is_symlink(dir_ / link)) << w.name << ": the link was replaced";
    const std::string text = testing::readText(dir_ / "real" / "target");
    EXPECT_EQ(text.substr(0, w.begins.size()), w.begins) << w.name;
    EXPECT_EQ(temporaries(), 0) << w.name;
    for (const auto& e : fs::directory_iterator(dir_ / "real")) {
      EXPECT_EQ(e.path().filename(), "target") << w.name << ": a temporary is left";
    }
    fs::remove(dir_ / link);
    fs::remove_all(dir_ / "real");
  }
}

// A FIFO gets the output through, and stays a FIFO; so does /dev/null.
TEST_F(OutputPolicy, AFifoAndADeviceAreWrittenThrough) {
  for (const Writer& w : writers(dir_.path())) {
    ASSERT_EQ(::mkfifo((dir_ / "fifo").c_str(), 0644), 0);
    // The reader gives up after 20 s, so that a writer that never opens the FIFO fails the test
    // instead of hanging it.
    const auto r = testing::runCommand(
        "cd '" + dir_.path().string() + "' && { timeout 20 cat fifo > got & } && " +
        testing::wfsimBinary() + " " + w.args("fifo") + "; status=$?; wait; exit $status");
    EXPECT_EQ(r.exitCode, 0) << w.name << ": " << r.out;
    struct stat st {};
    ASSERT_EQ(::stat((dir_ / "fifo").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << w.name << ": the FIFO was replaced";
    const std::string got = testing::readText(dir_ / "got");
    EXPECT_EQ(got.substr(0, w.begins.size()), w.begins) << w.name;
    fs::remove(dir_ / "fifo");
    fs::remove(dir_ / "got");

    const auto null = testing::runWfsim(w.args("/dev/null"), dir_.path().string());
    EXPECT_EQ(null.exitCode, 0) << w.name << ": " << null.out;
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << w.name << ": /dev/null was replaced";
    EXPECT_EQ(temporaries(), 0) << w.name;
  }
}

// "-" is standard output: the output alone goes there, the command's report to standard error.
TEST_F(OutputPolicy, DashIsStandardOutput) {
  for (const Writer& w : writers(dir_.path())) {
    const auto r = stdoutOf(w.args("-"));
    EXPECT_EQ(r.exitCode, 0) << w.name;
    EXPECT_EQ(r.out.substr(0, w.begins.size()), w.begins) << w.name;
    EXPECT_FALSE(fs::exists(dir_ / "-")) << w.name;
  }
  // A plan on standard output reads back whole: nothing else was printed there.
  const auto plan = stdoutOf("plan good.yaml -o -");
  testing::writeText(dir_ / "piped.yaml", plan.out);
  EXPECT_EQ(testing::runWfsim("validate good.yaml piped.yaml", dir_.path().string()).exitCode, 0);
  // Two outputs cannot both be standard output.
  const auto both = testing::runWfsim(
      "simulate good.yaml plan-good.yaml --execution ordered --executed-plan - -o -",
      dir_.path().string());
  EXPECT_EQ(both.exitCode, 2) << both.out;
  EXPECT_NE(both.out.find("--executed-plan: - is standard output, which -o - takes already"),
            std::string::npos)
      << both.out;
}

// A folder (or a socket) is no output: one line, exit 2, before any work, and nothing written.
TEST_F(OutputPolicy, AFolderIsRefused) {
  fs::create_directory(dir_ / "folder");
  for (const Writer& w : writers(dir_.path())) {
    if (w.name == "render") continue;  // a folder is where render writes PNG frames
    const auto r = testing::runWfsim(w.args("folder"), dir_.path().string());
    EXPECT_EQ(r.exitCode, 2) << w.name << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << w.name << ": " << r.out;
    EXPECT_NE(r.out.find("folder: is a folder: an output is a file, a device, a FIFO or -"),
              std::string::npos)
        << w.name << ": " << r.out;
    EXPECT_TRUE(fs::is_empty(dir_ / "folder")) << w.name;
  }
}

}  // namespace
}  // namespace wfsim
