// Headless rendering speed at 1280x720 (issue 3): a bare mjr_render + mjr_readPixels loop
// against xstiff's full frame (scene, end-effector trace, phase panels, time label, read-back,
// row flip, PNG written by the queue), measured in the same run and blocks alternated so the
// load of a shared machine hits both alike. Target: full / bare >= 0.9 (BM_FrameRatio's
// `ratio`). BM_PngEncode is the table behind PngOptions::Frames() and ::Figures().
//
//   xstiff_bench --benchmark_filter='Render|Png'
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "model/model.h"
#include "render/frame_renderer.h"
#include "render/frame_sequence.h"
#include "render/png_io.h"
#include "render/png_queue.h"
#include "output/run_renders.h"

namespace xstiff {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kBlock = 30;     // frames per timed block
constexpr double kFps = 30;    // of simulated time

StateTrajectory Swing(const mjModel* m, int samples) {
  StateTrajectory traj;
  traj.nq = m->nq;
  traj.nv = m->nv;
  for (int k = 0; k < samples; ++k) {
    const double t = 0.001 * k;
    const double q[2] = {0.8 * std::sin(7 * t), 0.6 * std::sin(9 * t + 0.5)};
    const double qdot[2] = {5.6 * std::cos(7 * t), 5.4 * std::cos(9 * t + 0.5)};
    traj.Append(t, q, qdot);
  }
  return traj;
}

ViewOptions BenchView(bool panels) {
  ViewOptions options;
  FreeCamera cam;
  cam.lookat[2] = -0.35;
  cam.distance = 1.9;
  cam.elevation = -10;
  options.camera = cam;
  options.trace_site = "ee";
  options.label = "coupled";
  options.phase_panels = panels;
  return options;
}

// Everything a benchmark draws with; made before timing starts, destroyed when it ends (not
// from a static destructor: see render/gl_context.h).
struct Bench {
  ModelPtr model = LoadModel(std::string(XSTIFF_SOURCE_DIR) + "/models/double_pendulum.xml");
  StateTrajectory traj = Swing(model.get(), static_cast<int>(1000 * (4 * kBlock + 1) / kFps));
  FrameRenderer renderer{model.get(), RenderSettings()};
  RenderView full_view{model.get(), traj, BenchView(true)};
  RenderView plain_view{model.get(), traj, BenchView(false)};
  std::string out = "/tmp/xstiff_render_bench_" + std::to_string(getpid());
  Bench() { CheckWritableFolder(out); }
  ~Bench() { std::filesystem::remove_all(out); }

  // the same poses and scene as the full frame (the panel-free view, so the scene fills the
  // frame as in any headless renderer's bare loop), then only render + read back
  double BareBlock(int first) {
    Image image(renderer.Full().width, renderer.Full().height);
    renderer.Context().Bind();
    const auto t0 = Clock::now();
    for (int f = first; f < first + kBlock; ++f) {
      plain_view.Pose(f / kFps);
      mjr_render(renderer.Full(), &plain_view.Scene(), renderer.Context().Con());
      mjr_readPixels(image.rgb.data(), nullptr, renderer.Full(), renderer.Context().Con());
    }
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  // what RenderFrames does per frame, including waiting for the last PNG
  double FullBlock(int first) {
    PngWriteQueue queue(PngOptions::Frames(), 1, 4);
    const auto t0 = Clock::now();
    for (int f = first; f < first + kBlock; ++f) {
      renderer.Draw(full_view, f / kFps);
      Image image = queue.TakeBuffer();
      renderer.ReadBottomUp(image);
      char name[32];
      std::snprintf(name, sizeof(name), "/frame_%05d.png", f - first);
      QueueFrame(renderer, queue, out + name, std::move(image));
    }
    queue.Finish();
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }
};

void BM_RenderBareLoop(benchmark::State& state) {
  Bench bench;
  bench.BareBlock(0);  // warm-up: shader compilation, first-touch allocations
  double seconds = 0;
  for (auto _ : state) seconds += bench.BareBlock(0);
  state.counters["fps"] = kBlock * state.iterations() / seconds;
  ReleaseThreadRenderers();
}
BENCHMARK(BM_RenderBareLoop)->Iterations(3)->Unit(benchmark::kMillisecond);

void BM_RenderFullFrame(benchmark::State& state) {
  Bench bench;
  bench.FullBlock(0);
  double seconds = 0;
  for (auto _ : state) seconds += bench.FullBlock(0);
  state.counters["fps"] = kBlock * state.iterations() / seconds;
  ReleaseThreadRenderers();
}
BENCHMARK(BM_RenderFullFrame)->Iterations(3)->Unit(benchmark::kMillisecond);

// Paired blocks, order alternating; the ratio of the summed times is what holds when other
// jobs share the two cores.
void BM_RenderFrameRatio(benchmark::State& state) {
  Bench bench;
  bench.BareBlock(0);
  bench.FullBlock(0);
  double bare = 0, full = 0;
  int round = 0;
  for (auto _ : state) {
    if (round++ % 2 == 0) {
      bare += bench.BareBlock(kBlock);
      full += bench.FullBlock(kBlock);
    } else {
      full += bench.FullBlock(kBlock);
      bare += bench.BareBlock(kBlock);
    }
  }
  const double frames = static_cast<double>(kBlock) * state.iterations();
  state.counters["bare_fps"] = frames / bare;
  state.counters["full_fps"] = frames / full;
  state.counters["ratio"] = bare / full;  // full fps / bare fps; target >= 0.9
  std::printf("1280x720 %s: bare render+readPixels %.1f fps, full frame pipeline %.1f fps, ratio %.3f "
              "(target >= 0.9)\n",
              bench.renderer.Context().Gl().Description().c_str(), frames / bare, frames / full, bare / full);
  ReleaseThreadRenderers();
}
BENCHMARK(BM_RenderFrameRatio)->Iterations(6)->Unit(benchmark::kMillisecond);

// Encoding one 1280x720 frame: arg 0 zlib level, arg 1 filter (0 none, 1 sub, 2 up, 3 Paeth,
// 4 adaptive); `kB` is the file size.
void BM_PngEncode(benchmark::State& state) {
  Image image;
  {
    Bench bench;
    image = bench.renderer.Render(bench.full_view, 1.0);
  }
  const PngFilter filters[] = {PngFilter::kNone, PngFilter::kSub, PngFilter::kUp, PngFilter::kPaeth,
                               PngFilter::kAdaptive};
  const PngOptions options{static_cast<int>(state.range(0)), filters[state.range(1)], PngStrategy::kDefault};
  size_t bytes = 0;
  for (auto _ : state) bytes = EncodePng(image, options).size();
  state.counters["kB"] = bytes / 1024.0;
  ReleaseThreadRenderers();
}
BENCHMARK(BM_PngEncode)
    ->Args({1, 0})->Args({1, 2})->Args({3, 0})->Args({6, 3})->Args({6, 4})
    ->Iterations(10)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace xstiff
