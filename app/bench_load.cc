#include "bench_load.h"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "batch/batch_runner.h"
#include "batch/progress.h"
#include "batch/resource_usage.h"
#include "common/errors.h"
#include "render/gl_context.h"

namespace xstiff::cli {
namespace {

namespace fs = std::filesystem;

// Growth of the memory the process holds (RSS after malloc_trim) from the end of chunk 2 to the
// end of the last chunk (chunk 1 warms up: thread arenas, MuJoCo and Mesa caches) above which
// the sweep counts as leaking. Untrimmed RSS is reported too; it also holds the freed pages
// glibc keeps in each worker thread's arena (measured: ~140 MiB of 240 MiB).
constexpr double kFlatRatio = 1.10;

struct Model {
  const char* file;
  std::vector<double> q, qd;
};

const Model kModels[] = {
    {"models/double_pendulum.xml", {0.1, -0.2}, {3, -2}},
    {"models/seven_dof_arm.xml", {0, 0, 0, 0, 0, 0, 0}, {1, -0.5, 0.8, -1, 0.6, -0.7, 0.9}},
    {"models/panda.xml", {0, -0.785, 0, -2.356, 0, 1.571, 0.785}, {0.5, -0.4, 0.3, -0.5, 0.6, -0.3, 0.4}},
};

std::string List(const std::vector<double>& v, double scale = 1) {
  std::string text = "[";
  for (size_t j = 0; j < v.size(); ++j) text += (j ? ", " : "") + std::to_string(scale * v[j]);
  return text + "]";
}

// Run i's spring: the four laws (and none) in turn, each with a parameter of its own.
std::string StiffnessYaml(int i, int n) {
  switch ((i / 3) % 5) {
    case 0: return "{law: none}";
    case 1: return "{law: diagonal, k: " + std::to_string(10 + 0.05 * i) + "}";
    case 2: return "{law: scaled_inertia, lambda: " + std::to_string(20 + 0.02 * i) + ", mode: fixed}";
    case 3: return "{law: scaled_inertia, lambda: " + std::to_string(20 + 0.02 * i) + ", mode: configuration}";
  }
  std::string rows;  // symmetric, diagonally dominant: positive definite, with cross terms
  for (int r = 0; r < n; ++r) {
    std::vector<double> row(n, 0.0);
    for (int c = 0; c < n; ++c) row[c] = r == c ? 40 + 3 * r + 0.01 * i : (std::abs(r - c) == 1 ? 2 : 0);
    rows += (r ? ", " : "") + List(row);
  }
  return "{law: matrix, K: [" + rows + "]}";
}

// The scenario files of runs [first, first + count): one per model, run i is variant r<i> of
// model i % 3; 0.2 s of RK4 at 1 ms, recorded at 1 kHz. The run list interleaves the models.
void ChunkScenarios(const fs::path& dir, int first, int count, bool render, std::vector<ScenarioFile>& files,
                    std::vector<RunRef>& runs) {
  fs::create_directories(dir);
  std::vector<std::string> yaml;
  for (const Model& m : kModels) {
    yaml.push_back("model: " + std::string(XSTIFF_SOURCE_DIR) + "/" + m.file +
                   "\nduration: 0.2\ngravity: false\ninitial: {q: " + List(m.q) + ", qd: " + List(m.qd) + "}\n" +
                   (render ? "render: {width: 160, height: 120, fps: 20, shadows: false}\n" : "") + "variants:\n");
  }
  std::vector<size_t> variants(yaml.size(), 0);
  for (int i = first; i < first + count; ++i) {
    const size_t f = static_cast<size_t>(i % 3);
    yaml[f] += "  r" + std::to_string(i) + ":\n    stiffness: " + StiffnessYaml(i, static_cast<int>(kModels[f].q.size())) +
               "\n    initial: {q: " + List(kModels[f].q) + ", qd: " + List(kModels[f].qd, 1 + 1e-4 * i) + "}\n";
    runs.push_back({f, variants[f]++});
  }
  for (size_t f = 0; f < yaml.size(); ++f) {
    const fs::path path = dir / ("load_m" + std::to_string(f) + ".yaml");
    std::ofstream(path) << yaml[f];
    files.push_back(LoadScenarioFile(path.string()));
  }
}

struct ChunkRow {
  int runs = 0, failed = 0;
  long files = 0;  // written under the output folder by the chunk (CSV, JSON, YAML, PNG)
  double seconds = 0;
  ProcessResources resources;  // as the chunk left the process
  long trimmed_rss_kib = -1;   // RSS after ReleaseFreeHeap
  GlContext::Counts gl;
};

// Reads everything after a chunk (or before the first), then trims the heap and reads RSS again.
void Measure(ChunkRow& row) {
  row.resources = ReadProcessResources();
  row.gl = GlContext::ProcessCounts();
  ReleaseFreeHeap();
  row.trimmed_rss_kib = ReadProcessResources().rss_kib;
}

double Ratio(long last, long second) { return static_cast<double>(last) / static_cast<double>(second); }

std::string Mib(long kib) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << kib / 1024.0;
  return s.str();
}

void PrintRow(const std::string& label, const ChunkRow& row) {
  const ProcessResources& r = row.resources;
  std::cout << std::left << std::setw(8) << label << std::right << std::setw(6) << row.runs << std::setw(8) << row.failed
            << std::setw(7) << row.files << std::fixed << std::setprecision(1) << std::setw(9)
            << (row.seconds > 0 ? row.runs / row.seconds : 0) << std::setw(10) << Mib(r.rss_kib) << std::setw(10)
            << Mib(row.trimmed_rss_kib) << std::setw(10) << Mib(r.hwm_kib) << std::setw(10) << Mib(r.heap_kib)
            << std::setw(6) << r.mappings << std::setw(6) << r.open_fds << std::setw(9) << row.gl.created << std::setw(8)
            << row.gl.live() << "\n"
            << std::defaultfloat;
}

// Removes the sweep's temporary folder however the sweep ends.
struct RemoveOnExit {
  fs::path path;
  ~RemoveOnExit() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

}  // namespace

int RunLoadBench(const LoadBenchOptions& options) {
  if (options.runs < 1 || options.chunks < 2 || options.chunks > options.runs) {
    throw InputError("--load N --chunks C: need N >= C >= 2 (the first chunk warms up, the others are compared)");
  }
  const fs::path root = fs::temp_directory_path() / ("xstiff_load_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const RemoveOnExit cleanup{root};

  ChunkRow start;
  Measure(start);
  std::cout << "load: " << options.runs << " runs of 0.2 s (double pendulum, 7-DoF arm, Panda; none, diagonal, "
            << "scaled_inertia fixed/configuration, matrix) in " << options.chunks << " RunBatch chunks, jobs "
            << (options.jobs > 0 ? std::to_string(options.jobs) : "all cores") << ", outputs (CSV, JSON, 3 figures"
            << (options.render ? ", 160x120 frames" : "") << " per run) written to " << root.string()
            << " and deleted after each chunk\n";
  std::cout << "chunk     runs  failed  files   runs/s   RSS MiB  trim MiB   HWM MiB  heap MiB  maps   fds  GL made  GL live\n";
  PrintRow("before", start);

  std::vector<ChunkRow> rows;
  int failed = 0;
  for (int c = 0; c < options.chunks; ++c) {
    const int first = options.runs / options.chunks * c;
    const int count = c + 1 < options.chunks ? options.runs / options.chunks : options.runs - first;
    ChunkRow row;
    {
      std::vector<ScenarioFile> files;
      std::vector<RunRef> runs;
      ChunkScenarios(root / "scenarios", first, count, options.render, files, runs);
      BatchOptions batch;
      batch.out_dir = (root / "out").string();
      batch.jobs = options.jobs;
      batch.render_frames = options.render;
      batch.live_progress = Progress::TerminalWantsLive();
      const auto t0 = std::chrono::steady_clock::now();
      const BatchResult result = RunBatch(files, runs, batch);
      row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      row.runs = count;
      row.failed = result.Failed();
      for (const BatchRow& r : result.rows) {
        if (r.status != RunStatus::kPassed) std::cerr << r.scenario << "/" << r.variant << ": " << r.detail << "\n";
      }
    }
    std::error_code none;  // no folder if nothing was written
    for (auto e = fs::recursive_directory_iterator(root / "out", none); e != fs::recursive_directory_iterator(); ++e) {
      row.files += e->is_regular_file();
    }
    fs::remove_all(root);  // outputs and scenarios gone: what stays is what the process kept
    Measure(row);
    failed += row.failed;
    rows.push_back(row);
    PrintRow(std::to_string(c + 1), row);
  }

  // chunk 1 warms up; growth from the end of chunk 2 to the end of the last one is what more
  // runs cost. A figure renderer per worker is cached for one RunBatch (thread_local), so no GL
  // context may outlive a chunk.
  const ChunkRow& second = rows[1];
  const ChunkRow& last = rows.back();
  int runs_between = 0;
  for (size_t c = 2; c < rows.size(); ++c) runs_between += rows[c].runs;
  const double held = Ratio(last.trimmed_rss_kib, second.trimmed_rss_kib);
  const double resident = Ratio(last.resources.rss_kib, second.resources.rss_kib);
  const double heap_per_run =
      runs_between ? static_cast<double>(last.resources.heap_kib - second.resources.heap_kib) / runs_between : 0;
  const int fd_delta = last.resources.open_fds - start.resources.open_fds;
  const long gl_delta = last.gl.live() - start.gl.live();
  double seconds = 0;
  for (const ChunkRow& r : rows) seconds += r.seconds;
  const bool flat = held <= kFlatRatio && fd_delta == 0 && gl_delta == 0;
  std::cout << std::fixed << std::setprecision(3) << "verdict: " << (flat && failed == 0 ? "FLAT" : "NOT FLAT")
            << ": chunk 2 -> " << rows.size() << ": held memory (RSS after trim) x" << held << " (limit x"
            << kFlatRatio << "), RSS x" << resident << ", heap " << std::showpos << std::setprecision(2) << heap_per_run
            << std::noshowpos << " KiB/run over " << runs_between << " runs; peak (HWM) " << Mib(last.resources.hwm_kib)
            << " MiB; fds " << start.resources.open_fds << " -> " << last.resources.open_fds << " (" << std::showpos
            << fd_delta << std::noshowpos << "); GL contexts live " << start.gl.live() << " -> " << last.gl.live() << " ("
            << std::showpos << gl_delta << std::noshowpos << "; " << last.gl.created - start.gl.created << " made, "
            << last.gl.destroyed - start.gl.destroyed << " destroyed); " << std::setprecision(1) << options.runs / seconds << " runs/s overall; " << failed
            << " runs failed\n"
            << std::defaultfloat;
  return flat && failed == 0 ? 0 : 1;
}

}  // namespace xstiff::cli
