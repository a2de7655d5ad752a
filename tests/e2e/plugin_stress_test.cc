// The stiffness plugin under concurrency: mjcb_passive is one process-wide pointer and the
// force set is bound per thread (stiffness/passive_dispatch.h). 200 short runs of three models
// and every law, each with its own parameters, run on 8 threads (more than the cores, so the
// scheduler interleaves them at arbitrary points) must give bit-for-bit the results of the same
// runs one after another. A binding seen by the wrong thread adds no force (Owns fails) or the
// wrong one, and changes the numbers: with the binding made a plain global instead of
// thread_local, 82 of the 200 batch runs and 88 of the RunVariant runs differed (measured).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <set>
#include <thread>

#include "batch/batch_runner.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

constexpr int kRuns = 200;
constexpr int kThreads = 8;
constexpr int kLaws = 5;  // none, diagonal, scaled_inertia fixed, scaled_inertia configuration, matrix

struct ModelCase {
  const char* file;
  std::vector<double> q, qd;  // the initial state every sprung run of the model shares
};

const ModelCase kModels[] = {
    {"models/double_pendulum.xml", {0.1, -0.2}, {3, -2}},
    {"models/seven_dof_arm.xml", {0, 0, 0, 0, 0, 0, 0}, {1, -0.5, 0.8, -1, 0.6, -0.7, 0.9}},
    {"models/panda.xml", {0, -0.785, 0, -2.356, 0, 1.571, 0.785}, {0.5, -0.4, 0.3, -0.5, 0.6, -0.3, 0.4}},
};

std::string List(const std::vector<double>& v, double scale = 1) {
  std::string text = "[";
  for (size_t j = 0; j < v.size(); ++j) text += (j ? ", " : "") + std::to_string(scale * v[j]);
  return text + "]";
}

int LawOf(int i) { return (i / 3) % kLaws; }

// The stiffness of run i: every run of a law has its own parameter.
std::string StiffnessYaml(int i, int n) {
  switch (LawOf(i)) {
    case 0: return "{law: none}";
    case 1: return "{law: diagonal, k: " + std::to_string(10 + 0.5 * i) + "}";
    case 2: return "{law: scaled_inertia, lambda: " + std::to_string(20 + 0.25 * i) + ", mode: fixed}";
    case 3: return "{law: scaled_inertia, lambda: " + std::to_string(20 + 0.25 * i) + ", mode: configuration}";
  }
  // matrix: symmetric, diagonally dominant (so positive definite), with cross-coupling terms
  std::string rows;
  for (int r = 0; r < n; ++r) {
    std::vector<double> row(n, 0.0);
    for (int c = 0; c < n; ++c) row[c] = r == c ? 40 + 3 * r + 0.1 * i : (std::abs(r - c) == 1 ? 1 + 0.01 * i : 0);
    rows += (r ? ", " : "") + List(row);
  }
  return "{law: matrix, K: [" + rows + "]}";
}

// One scenario file per model; run i is variant r<i> of model i % 3, so neighbouring runs (which
// the pool starts at the same time) are different models with different laws. Sprung runs of a
// model all start from the model's state, so only their forces tell them apart; a "none" run
// has no force and gets its own initial velocity scale instead. Some pendulum runs also cancel
// the bias (a second force in the bound set).
std::vector<ScenarioFile> StressFiles(const fs::path& dir) {
  std::vector<std::string> yaml;
  for (const ModelCase& m : kModels) {
    yaml.push_back("model: " + test::SourcePath(m.file) + "\nduration: 0.2\ngravity: false\ninitial: {q: " +
                   List(m.q) + ", qd: " + List(m.qd) + "}\nvariants:\n");
  }
  for (int i = 0; i < kRuns; ++i) {
    const ModelCase& m = kModels[i % 3];
    std::string& y = yaml[i % 3];
    y += "  r" + std::to_string(i) + ":\n    stiffness: " + StiffnessYaml(i, static_cast<int>(m.q.size())) + "\n";
    if (i % 3 == 0 && (i / 15) % 2 == 1) y += "    cancel_bias: true\n";
    if (LawOf(i) == 0) y += "    initial: {q: " + List(m.q) + ", qd: " + List(m.qd, 1 + 0.01 * i) + "}\n";
  }
  std::vector<ScenarioFile> files;
  for (size_t m = 0; m < yaml.size(); ++m) {
    const fs::path path = dir / ("stress_m" + std::to_string(m) + ".yaml");
    test::WriteText(path, yaml[m]);
    files.push_back(LoadScenarioFile(path.string()));
  }
  return files;
}

// Runs in the interleaved order i = 0..199 (file i % 3, variant i / 3).
std::vector<RunRef> InterleavedRuns() {
  std::vector<RunRef> runs;
  for (int i = 0; i < kRuns; ++i) runs.push_back({static_cast<size_t>(i % 3), static_cast<size_t>(i / 3)});
  return runs;
}

// The exact bytes of a recording (bit-for-bit comparison, NaN included).
std::string Bytes(const Recording& rec) {
  std::string bytes;
  for (const std::string& c : rec.columns()) bytes += c + '\0';
  for (size_t r = 0; r < rec.rows(); ++r) {
    for (size_t c = 0; c < rec.columns().size(); ++c) {
      const double v = rec.at(r, c);
      char raw[sizeof v];
      std::memcpy(raw, &v, sizeof v);
      bytes.append(raw, sizeof v);
    }
  }
  return bytes;
}

std::string Bytes(const MetricValues& metrics) {
  std::string bytes;
  for (const auto& [name, v] : metrics) {
    char raw[sizeof v];
    std::memcpy(raw, &v, sizeof v);
    bytes += name + '\0' + std::string(raw, sizeof v);
  }
  return bytes;
}

const Scenario& ScenarioOf(const std::vector<ScenarioFile>& files, const RunRef& r) {
  return files.at(r.file).variants.at(r.variant);
}

// The reference, computed once per test process (ctest runs each test in its own): every run
// alone on this thread, one after another.
class PluginStress : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    files_ = StressFiles(test::TempDir("plugin_stress"));
    runs_ = InterleavedRuns();
    for (const RunRef& r : runs_) {
      const VariantOutcome o = RunVariant(ScenarioOf(files_, r));
      sequential_ok_.push_back(!o.run.diverged() && o.run.recording.rows() > 100);
      sequential_recordings_.push_back(Bytes(o.run.recording));
      sequential_metrics_.push_back(Bytes(o.metrics));
    }
  }
  // Every test first checks that it could fail: all 200 sequential results differ from each
  // other. Sprung runs of one model share their initial state, so they differ only through the
  // forces the plugin adds -- equal results under threads are not trivially true.
  void SetUp() override {
    ASSERT_EQ(sequential_ok_.size(), static_cast<size_t>(kRuns));
    for (int i = 0; i < kRuns; ++i) ASSERT_TRUE(sequential_ok_[i]) << "r" << i << " diverged or stopped early";
    ASSERT_EQ(std::set<std::string>(sequential_recordings_.begin(), sequential_recordings_.end()).size(),
              static_cast<size_t>(kRuns));
    // e.g. r3 and r33: pendulum, diagonal, same start, k = 11.5 vs 26.5 N·m/rad
    const Scenario& a = ScenarioOf(files_, runs_[3]);
    const Scenario& b = ScenarioOf(files_, runs_[33]);
    ASSERT_EQ(a.stiffness.law, "diagonal");
    ASSERT_EQ(b.stiffness.law, "diagonal");
    ASSERT_EQ(a.cancel_bias, b.cancel_bias);
    ASSERT_EQ(a.initial.q, b.initial.q);
    ASSERT_EQ(a.initial.qd, b.initial.qd);
    ASSERT_NE(sequential_recordings_[3], sequential_recordings_[33]);
  }

  static inline std::vector<ScenarioFile> files_;
  static inline std::vector<RunRef> runs_;
  static inline std::vector<bool> sequential_ok_;
  static inline std::vector<std::string> sequential_recordings_, sequential_metrics_;
};

// The batch path: RunBatch on 8 workers, metrics (computed from each whole recording) bit for
// bit equal to the sequential runs'.
TEST_F(PluginStress, RunBatchOnEightThreadsEqualsSequentialBitForBit) {
  BatchOptions options;  // no out_dir: outcomes in memory only
  options.jobs = kThreads;
  const BatchResult result = RunBatch(files_, runs_, options);
  ASSERT_EQ(result.Failed(), 0);
  // result.files[f] holds file f's outcomes in run-list order, i.e. variants 0, 1, 2, ...
  std::string differing;
  for (int i = 0; i < kRuns; ++i) {
    const RunRef& r = runs_[i];
    ASSERT_LT(r.variant, result.files[r.file].size());
    const VariantOutcome& o = result.files[r.file][r.variant];
    ASSERT_EQ(o.scenario.variant, "r" + std::to_string(i));
    if (Bytes(o.metrics) != sequential_metrics_[i]) differing += " r" + std::to_string(i);
  }
  EXPECT_EQ(differing, "") << "runs whose metrics differ from the sequential runs'";
}

// The per-run function the batch workers call (RunVariant), on 8 threads taking runs from a
// shared counter as RunBatch's pool does: every recorded sample bit for bit equal.
TEST_F(PluginStress, RunVariantOnEightThreadsEqualsSequentialBitForBit) {
  std::vector<std::string> recordings(kRuns), metrics(kRuns);
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t) {
    pool.emplace_back([&] {
      for (int i; (i = next++) < kRuns;) {
        const VariantOutcome o = RunVariant(ScenarioOf(files_, runs_[i]));
        recordings[i] = Bytes(o.run.recording);
        metrics[i] = Bytes(o.metrics);
      }
    });
  }
  for (std::thread& t : pool) t.join();
  std::string differing;
  for (int i = 0; i < kRuns; ++i) {
    if (recordings[i] != sequential_recordings_[i] || metrics[i] != sequential_metrics_[i]) {
      differing += " r" + std::to_string(i);
    }
  }
  EXPECT_EQ(differing, "") << "runs whose recording or metrics differ from the sequential runs'";
}

}  // namespace
}  // namespace xstiff
