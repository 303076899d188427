// SPDX-License-Identifier: MIT
// Worker processes: records, crashes, exit codes, the wall-time limit, and a batch killed with
// SIGKILL mid-run then resumed. Workers are /bin/sh one-liners standing in for `dgap run`.
#include "dgap/tools/bench_launcher.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "dgap/tools/bench_results.hpp"
#include "support/bench_test_support.hpp"
#include "support/test_paths.hpp"

namespace dgap::tools {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

/// A worker running `script` in sh; the episode's scenario name is $1.
WorkerCommand Shell(const std::string& script) {
  return [script](const EpisodeSpec& e) {
    return std::vector<std::string>{"/bin/sh", "-c", script, "sh", e.scenario};
  };
}

/// A worker printing FakeRecord(episode) after `delay` seconds.
WorkerCommand FakeWorker(double delay) {
  return [delay](const EpisodeSpec& e) {
    const std::string record = test::FakeRecord(e, 0.0).dump();
    return std::vector<std::string>{
        "/bin/sh", "-c", "sleep " + std::to_string(delay) + "; printf '%s\\n' '" + record + "'"};
  };
}

FinishedEpisode RunOne(const WorkerCommand& command, double timeout_wall = 30.0) {
  ProcessLauncher launcher(command, timeout_wall);
  launcher.Start(7, {"path", "w", "s1", "/x/s1.yaml", ""});
  const std::optional<FinishedEpisode> f = launcher.WaitAny();
  EXPECT_TRUE(f.has_value());
  return f.value_or(FinishedEpisode{});
}

TEST(WorkerFailure, NamesSignalExitCodeTimeoutAndMissingRecord) {
  EXPECT_EQ(WorkerFailure(0, false, 600, "{\"a\":1}\n", ""), "");
  EXPECT_THAT(WorkerFailure(SIGSEGV, false, 600, "", "boom\n"), HasSubstr("killed by signal 11"));
  EXPECT_EQ(WorkerFailure(3 << 8, false, 600, "", "bad input\n"), "exit code 3: bad input");
  EXPECT_EQ(WorkerFailure(SIGKILL, true, 600, "", ""), "wall-time limit exceeded (600 s): killed");
  EXPECT_THAT(WorkerFailure(0, false, 600, "not json", ""), HasSubstr("no JSON record"));
}

TEST(ProcessLauncher, ReadsTheRecordFromStdout) {
  const FinishedEpisode f = RunOne(Shell("echo noise >&2; printf '{\"scenario\": \"%s\"}\\n' $1"));
  EXPECT_EQ(f.id, 7u);
  ASSERT_TRUE(f.record.has_value()) << f.error;
  EXPECT_EQ((*f.record)["scenario"], "s1");
}

TEST(ProcessLauncher, ACrashIsAnErrorWithTheSignalAndStderr) {
  const FinishedEpisode f = RunOne(Shell("echo 'about to crash' >&2; kill -SEGV $$"));
  EXPECT_FALSE(f.record.has_value());
  EXPECT_THAT(f.error, HasSubstr("killed by signal 11"));
  EXPECT_THAT(f.error, HasSubstr("about to crash"));
}

TEST(ProcessLauncher, ANonZeroExitIsAnErrorWithTheCode) {
  const FinishedEpisode f = RunOne(Shell("echo 'dgap: error: bad scenario' >&2; exit 2"));
  EXPECT_EQ(f.error, "exit code 2: dgap: error: bad scenario");
}

TEST(ProcessLauncher, AnExecFailureIsAnError) {
  const FinishedEpisode f =
      RunOne([](const EpisodeSpec&) { return std::vector<std::string>{"/nonexistent/dgap"}; });
  EXPECT_THAT(f.error, HasSubstr("exit code 127"));
}

TEST(ProcessLauncher, AWorkerOverTheWallTimeLimitIsKilled) {
  // the grandchild `sleep` keeps the pipes open: the whole process group must go
  const FinishedEpisode f = RunOne(Shell("sleep 30; echo '{}'"), /*timeout_wall=*/0.3);
  EXPECT_EQ(f.error, "wall-time limit exceeded (0.3 s): killed");
  EXPECT_LT(f.wall_time, 10.0);
}

TEST(ProcessLauncher, RunsWorkersConcurrentlyAndReturnsEachOnce) {
  ProcessLauncher launcher(FakeWorker(0.05), 30.0);
  const auto episodes = test::FakeEpisodes(1, 1, 4);
  for (std::size_t i = 0; i < episodes.size(); ++i) launcher.Start(i, episodes[i]);
  std::set<std::size_t> ids;
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const auto f = launcher.WaitAny();
    ASSERT_TRUE(f.has_value());
    ASSERT_TRUE(f->record.has_value()) << f->error;
    EXPECT_EQ((*f->record)["scenario"], episodes[f->id].scenario);
    ids.insert(f->id);
  }
  EXPECT_EQ(ids.size(), episodes.size());
}

TEST(ProcessLauncher, AnInterruptAbandonsTheRunningWorkers) {
  ProcessLauncher launcher(Shell("sleep 30"), 60.0, [] { return true; });
  launcher.Start(0, {"path", "w", "s", "/x/s.yaml", ""});
  EXPECT_FALSE(launcher.WaitAny().has_value());
}

BatchSpec ProcessSpec(const std::string& dir) {
  BatchSpec spec;
  spec.episodes = test::FakeEpisodes(2, 2, 6);
  spec.jobs = 3;
  spec.out_dir = dir;
  return spec;
}

int LinesIn(const std::string& path) {
  const std::string text = test::ReadText(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(ProcessLauncher, ABatchKilledWithSigkillAndResumedEqualsAnUninterruptedOne) {
  const std::string full = test::TempDir("launcher_full");
  const std::string killed = test::TempDir("launcher_killed");
  {
    ProcessLauncher launcher(FakeWorker(0.0), 30.0);
    RunBatch(ProcessSpec(full), launcher);
  }
  const pid_t batch = fork();
  ASSERT_GE(batch, 0);
  if (batch == 0) {
    ProcessLauncher launcher(FakeWorker(0.05), 30.0);
    RunBatch(ProcessSpec(killed), launcher);
    _exit(0);
  }
  const std::string results = killed + "/results.jsonl";
  for (int i = 0; i < 2000 && LinesIn(results) < 5; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(batch, SIGKILL);
  int status = 0;
  waitpid(batch, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the batch finished before the kill";
  const int before = LinesIn(results);
  ASSERT_LT(before, 24);

  BatchSpec resume = ProcessSpec(killed);
  resume.resume = true;
  ProcessLauncher launcher(FakeWorker(0.0), 30.0);
  const BatchReport report = RunBatch(resume, launcher);
  EXPECT_GE(report.progress.resumed, 5);
  EXPECT_EQ(report.progress.done, 24);
  EXPECT_EQ(LinesIn(results), 24);
  EXPECT_EQ(CanonicalHash(test::RecordsIn(killed)), CanonicalHash(test::RecordsIn(full)));
}

/// A persistent worker in sh standing in for `dgap worker`: per input line (["SCENARIO"]) it
/// answers {"scenario": ..., "pid": ...}; scenario "crash" kills the worker, "hang" sleeps, "bad"
/// answers as `dgap run` exiting 2 would.
std::vector<std::string> ShellWorker() {
  return {"/bin/sh", "-c",
          "while IFS= read -r line; do s=${line#'[\"'}; s=${s%'\"]'}; case $s in "
          "crash) echo 'about to crash' >&2; kill -SEGV $$;; "
          "hang) sleep 30;; "
          "bad) echo 'dgap: error: bad scenario' >&2; printf '{\"dgap_worker_exit\":2}\\n';; "
          "*) echo \"noise for $s\" >&2; printf '{\"scenario\":\"%s\",\"pid\":%d}\\n' \"$s\" $$;; "
          "esac; done"};
}

RunArguments ScenarioOnly() {
  return [](const EpisodeSpec& e) { return std::vector<std::string>{e.scenario}; };
}

EpisodeSpec Named(const std::string& scenario) { return {"path", "w", scenario, "/x.yaml", ""}; }

/// Runs `scenarios` one at a time in `pool`: the finished episodes in order.
std::vector<FinishedEpisode> RunInTurn(WorkerPool& pool,
                                       const std::vector<std::string>& scenarios) {
  std::vector<FinishedEpisode> finished;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    pool.Start(i, Named(scenarios[i]));
    std::optional<FinishedEpisode> f = pool.WaitAny();
    EXPECT_TRUE(f.has_value());
    if (f) finished.push_back(*f);
  }
  return finished;
}

TEST(WorkerPool, OneWorkerRunsEpisodeAfterEpisode) {
  WorkerPool pool(ShellWorker(), ScenarioOnly(), 30.0);
  const std::vector<FinishedEpisode> f = RunInTurn(pool, {"s1", "s2", "s3"});
  ASSERT_EQ(f.size(), 3u);
  for (std::size_t i = 0; i < f.size(); ++i) {
    ASSERT_TRUE(f[i].record.has_value()) << f[i].error;
    EXPECT_EQ(f[i].id, i);
    EXPECT_EQ((*f[i].record)["scenario"], "s" + std::to_string(i + 1));
    EXPECT_EQ((*f[i].record)["pid"], (*f[0].record)["pid"]);
  }
  EXPECT_EQ(pool.workers_started(), 1);
}

TEST(WorkerPool, AWorkerCrashingOnEpisodeKLosesNothingElse) {
  WorkerPool pool(ShellWorker(), ScenarioOnly(), 30.0);
  const std::vector<FinishedEpisode> f = RunInTurn(pool, {"s1", "crash", "s3", "s4"});
  ASSERT_EQ(f.size(), 4u);
  EXPECT_FALSE(f[1].record.has_value());
  EXPECT_THAT(f[1].error, HasSubstr("killed by signal 11"));
  EXPECT_THAT(f[1].error, HasSubstr("about to crash"));
  for (std::size_t i : {0u, 2u, 3u}) ASSERT_TRUE(f[i].record.has_value()) << f[i].error;
  EXPECT_NE((*f[2].record)["pid"], (*f[0].record)["pid"]);  // replaced
  EXPECT_EQ((*f[3].record)["pid"], (*f[2].record)["pid"]);
  EXPECT_EQ(pool.workers_started(), 2);
}

TEST(WorkerPool, AWorkerOverTheWallTimeLimitIsKilledAndReplaced) {
  WorkerPool pool(ShellWorker(), ScenarioOnly(), /*timeout_wall=*/0.3);
  const std::vector<FinishedEpisode> f = RunInTurn(pool, {"s1", "hang", "s3"});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[1].error, "wall-time limit exceeded (0.3 s): killed");
  EXPECT_LT(f[1].wall_time, 10.0);
  ASSERT_TRUE(f[2].record.has_value()) << f[2].error;
  EXPECT_EQ(pool.workers_started(), 2);
}

TEST(WorkerPool, BadInputIsTheExitCodeWithThisEpisodesMessageOnly) {
  WorkerPool pool(ShellWorker(), ScenarioOnly(), 30.0);
  const std::vector<FinishedEpisode> f = RunInTurn(pool, {"s1", "bad", "s3"});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[1].error, "exit code 2: dgap: error: bad scenario");  // not s1's noise
  ASSERT_TRUE(f[2].record.has_value()) << f[2].error;
  EXPECT_EQ(pool.workers_started(), 1);
}

TEST(WorkerPool, RunsWorkersConcurrentlyAndReturnsEachOnce) {
  WorkerPool pool(ShellWorker(), ScenarioOnly(), 30.0);
  const auto episodes = test::FakeEpisodes(1, 1, 3);
  std::set<std::size_t> ids;
  for (std::size_t i = 0; i < episodes.size(); ++i) pool.Start(i, episodes[i]);
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const auto f = pool.WaitAny();
    ASSERT_TRUE(f.has_value());
    ASSERT_TRUE(f->record.has_value()) << f->error;
    EXPECT_EQ((*f->record)["scenario"], episodes[f->id].scenario);
    ids.insert(f->id);
  }
  EXPECT_EQ(ids.size(), episodes.size());
  EXPECT_EQ(pool.workers_started(), 3);
}

TEST(WorkerPool, AnInterruptAbandonsTheRunningWorkers) {
  WorkerPool pool(ShellWorker(), ScenarioOnly(), 60.0, [] { return true; });
  pool.Start(0, Named("hang"));
  EXPECT_FALSE(pool.WaitAny().has_value());
}

}  // namespace
}  // namespace dgap::tools
