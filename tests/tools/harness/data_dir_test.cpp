// SPDX-License-Identifier: MIT
#include "dgap/tools/data_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "dgap/sim/input_error.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

namespace fs = std::filesystem;

/// Sets DGAP_DATA_DIR (or unsets it) for one test and restores it afterwards.
class ScopedDataDir {
 public:
  explicit ScopedDataDir(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("DGAP_DATA_DIR")) old_ = old;
    if (value) {
      setenv("DGAP_DATA_DIR", value->c_str(), 1);
    } else {
      unsetenv("DGAP_DATA_DIR");
    }
  }
  ~ScopedDataDir() {
    if (old_) {
      setenv("DGAP_DATA_DIR", old_->c_str(), 1);
    } else {
      unsetenv("DGAP_DATA_DIR");
    }
  }

 private:
  std::optional<std::string> old_;
};

TEST(DataDir, TheBuildTreeHasADataFolderBesideItsExecutables) {
  const ScopedDataDir env(std::nullopt);
  const fs::path dir = DataDir();
  EXPECT_EQ(dir.filename(), "dgap");
  EXPECT_TRUE(fs::is_regular_file(DataPath("worlds/hospital.yaml")));
  EXPECT_TRUE(fs::is_regular_file(DataPath("scenarios/empty/empty_00.yaml")));
  EXPECT_TRUE(fs::is_regular_file(DataPath("results/results.jsonl")));
  EXPECT_TRUE(fs::is_regular_file(DataPath("tools/plots/bench_plots.py")));
  EXPECT_EQ(fs::canonical(DataPath("worlds/hospital.yaml")),
            fs::canonical(test::SourcePath("worlds/hospital.yaml")));
}

TEST(DataDir, TheEnvironmentVariableWins) {
  const std::string dir = test::TempDir("data_dir_env");
  const ScopedDataDir env(dir);
  EXPECT_EQ(DataDir(), fs::path(dir));
  EXPECT_EQ(DataPath("worlds"), fs::path(dir) / "worlds");
}

TEST(DataDir, AnEnvironmentVariableThatIsNoFolderIsAnInputError) {
  const std::string dir = test::TempDir("data_dir_bad");
  const ScopedDataDir env(dir + "/missing");
  try {
    DataDir();
    ADD_FAILURE() << "accepted a missing folder";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.key(), "DGAP_DATA_DIR");
    EXPECT_EQ(e.file(), dir + "/missing");
  }
}

TEST(WorldFile, AFileOrTheNameOfAWorldInTheDataFolder) {
  const ScopedDataDir env(std::nullopt);
  const std::string file = test::SourcePath("worlds/empty.yaml");
  EXPECT_EQ(WorldFile(file, "--world"), file);
  EXPECT_EQ(fs::canonical(WorldFile("empty", "--world")), fs::canonical(file));
}

TEST(WorldFile, AnythingElseIsAnInputErrorListingTheWorlds) {
  const ScopedDataDir env(std::nullopt);
  for (const std::string argument : {"atlantis", "worlds/empty", "/no/such/file.yaml"}) {
    try {
      WorldFile(argument, "--world");
      ADD_FAILURE() << "accepted " << argument;
    } catch (const sim::InputError& e) {
      EXPECT_EQ(e.key(), "--world");
      EXPECT_NE(std::string(e.what()).find("'" + argument + "' is neither a file nor a world"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("(available: empty, factory, hospital"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace dgap::tools
