#include "output/run_renders.h"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "common/cancellation.h"
#include "common/errors.h"
#include "common/input_file.h"
#include "common/work_pool.h"
#include "render/frame_renderer.h"
#include "figures/comparison_plots.h"
#include "output/outcome_json.h"
#include "figures/paper_figures.h"
#include "figures/paper_words.h"
#include "figures/run_pictures.h"
#include "output/paper_figure_files.h"
#include "render/frame_sequence.h"
#include "render/gl_context.h"
#include "plot/paper_plot.h"
#include "render/phase_panels.h"
#include "render/picture_overlay.h"
#include "render/picture_series.h"
#include "render/png_io.h"
#include "render/recording_trajectory.h"
#include "render/video.h"
#include "record/atomic_file.h"
#include "scenario/scenario_model.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// A run whose pictures failed is not "ok": its metrics.json (written before the pictures, by
// variant_outputs.h) gets status "error", passed false and the failure as its reason. No
// --resume or merge takes "error" for a finished run (run/variant_outcome.h RunEndingNamed knows
// no such ending), so the run is made again.
void RecordRenderFailure(const VariantFolder& folder, const std::string& what) {
  Json j;
  try {
    j = Json::parse(ReadInputFile({folder.Metrics(), "run's metrics.json", std::size_t{16} << 20}));
  } catch (const std::exception&) {
    return;  // no metrics.json to correct (it was not written, or is not this version's)
  }
  if (!j.is_object()) return;
  j["status"] = "error";
  j["passed"] = false;
  j["reason"] = "the run's pictures failed: " + what;
  WriteFileAtomic(folder.Metrics(), j.dump(2) + "\n");
}

// The model's slide joints: their pictures are in m and m/s, every other joint's in rad.
std::vector<std::string> SlideJoints(const mjModel* m) {
  std::vector<std::string> slides;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_SLIDE) slides.push_back(mj_id2name(m, mjOBJ_JOINT, j));
  }
  return slides;
}

RenderSpec SpecOf(const Scenario& s) {
  if (s.render) return *s.render;
  RenderSpec spec;
  spec.trace_site = s.record.site;
  return spec;
}

RenderSettings SettingsOf(const RenderSpec& spec) {
  RenderSettings settings;
  settings.width = spec.width;
  settings.height = spec.height;
  return settings;
}

// The interaction force of each row, (T x 3) N, from the f_ext:x|y|z columns; empty without them.
std::vector<double> ForceOf(const Recording& rec) {
  const int x = rec.Find("f_ext:x"), y = rec.Find("f_ext:y"), z = rec.Find("f_ext:z");
  if (x < 0 || y < 0 || z < 0) return {};
  std::vector<double> force;
  force.reserve(3 * rec.rows());
  for (size_t k = 0; k < rec.rows(); ++k) {
    for (const int c : {x, y, z}) force.push_back(rec.at(k, c));
  }
  return force;
}

// Where the arrow of f_ext is drawn: the point of the first push or guide (the site, or a
// push's body origin); else (a hold, a replayed hand) the recorded site.
void SetForcePoint(const Scenario& s, ViewOptions& options) {
  options.force_site = s.record.site;
  const VirtualCouplingSpec* v = s.virtual_coupling();
  if (!v) return;
  for (const InteractionSpec& i : v->interactions) {
    if (const auto* push = std::get_if<PushSpec>(&i)) {
      options.force_site = push->body.empty() ? push->site : "";
      options.force_body = push->body;
      return;
    }
    if (const auto* guide = std::get_if<GuideSpec>(&i)) {
      options.force_site = guide->site;
      return;
    }
  }
}

// The view of a run: its camera, the phase panels of the joints that take part, and the
// interaction force `force` (T x 3 N, may be empty) as an arrow.
ViewOptions ViewOf(const RenderSpec& spec, const Scenario& s, const std::vector<double>& force) {
  const std::string& label = s.variant;
  ViewOptions options;
  // render.panels, else the joints that take part (the law's: 1, 2, 4 of a 1-2-4 experiment)
  options.phase_joints = spec.panels.empty() ? s.joints : spec.panels;
  if (!spec.camera.empty()) {
    options.camera = ModelCamera{spec.camera};
  } else if (spec.free_camera) {
    FreeCamera cam;
    for (int i = 0; i < 3; ++i) cam.lookat[i] = spec.free_camera->lookat[i];
    cam.distance = spec.free_camera->distance;
    cam.azimuth = spec.free_camera->azimuth;
    cam.elevation = spec.free_camera->elevation;
    options.camera = cam;
  }
  options.label = label;
  options.shadows = spec.shadows;
  options.trace_site = spec.trace_site;
  options.phase_panels = spec.phase_panels;
  options.force = force;
  if (!force.empty()) SetForcePoint(s, options);
  return options;
}

// Frames into `folder` (emptied first: a shorter run must not leave the old tail behind),
// then the video where asked for and possible.
// Returns a note for the console when the video could not be made ("" otherwise).
std::string WriteSequence(const std::string& folder, const std::string& video_path, double fps, const RenderRequest& request,
                          const std::string& what, const std::function<size_t(const SequenceOptions&)>& render) {
  std::error_code ignored;
  fs::remove_all(folder, ignored);
  SequenceOptions options;
  options.folder = folder;
  options.fps = fps;
  if (request.progress) {
    options.progress = [&request, what](size_t done, size_t total) { request.progress(what, done, total); };
  }
  render(options);
  if (!request.video) return "";
  const VideoResult video = EncodeVideo(folder, fps, video_path);
  return video.made ? "" : "note: " + video.note;
}

void WritePhaseCompare(const ScenarioFolder& folder, const ScenarioFile& file,
                       const std::vector<const RenderKeep*>& keeps) {
  const std::shared_ptr<const PreparedModel> m = PreparedModelOf(file.variants.front());
  // the report's variants when it names them (its table's columns), else all; one colour each
  const std::vector<std::string>& chosen = file.report.variants;
  std::vector<PhaseRun> runs;
  size_t left_out = 0;  // beyond the colours: solid orbits of one colour cannot be told apart
  for (const RenderKeep* k : keeps) {
    const bool wanted = chosen.empty() || std::find(chosen.begin(), chosen.end(), k->variant) != chosen.end();
    const Scenario* s = nullptr;
    for (const Scenario& v : file.variants) s = v.variant == k->variant ? &v : s;
    if (!wanted || !s) continue;
    if (runs.size() < kVariantColours) {
      runs.push_back({s, &k->phase});
    } else {
      ++left_out;
    }
  }
  if (runs.empty()) return;
  // the same joints as the runs' own phase portraits (the scenario's, else the first few)
  std::vector<std::string> names;
  std::vector<int> qposadr, dofadr;
  for (const PhaseJoint& j : PhaseJoints(m->get(), *runs.front().traj, file.variants.front().joints, m->get()->njnt)) {
    names.push_back(j.name), qposadr.push_back(j.qposadr), dofadr.push_back(j.dofadr);
  }
  if (names.empty()) return;
  WritePaperFigure(folder.PhaseCompare(), PhaseCompareFigure(runs, names, qposadr, dofadr, left_out), FigureFormat::kPng);
}

// The compare layout's frames of two runs; when they fail, both runs' metrics.json say so.
std::string WriteCompareFrames(const OutputLayout& out, const ScenarioFolder& folder, const ScenarioFile& file,
                               const RenderSpec& spec, const RenderKeep& left, const RenderKeep& right,
                               const RenderRequest& request) {
  const Scenario* ls = nullptr;
  const Scenario* rs = nullptr;
  for (const Scenario& s : file.variants) {
    if (s.variant == left.variant) ls = &s;
    if (s.variant == right.variant) rs = &s;
  }
  XSTIFF_CHECK(ls && rs);
  try {
    const std::shared_ptr<const PreparedModel> lm = PreparedModelOf(*ls), rm = PreparedModelOf(*rs);
    FrameRenderer renderer(lm->get(), SettingsOf(spec));
    RenderView lv(lm->get(), left.full, ViewOf(spec, *ls, left.force));
    RenderView rv(rm->get(), right.full, ViewOf(spec, *rs, right.force));
    return WriteSequence(folder.CompareFrames(), folder.CompareVideo(), spec.fps, request, file.name + "/compare",
                         [&](const SequenceOptions& o) { return RenderCompareFrames(renderer, lv, rv, o); });
  } catch (const std::exception& e) {
    for (const Scenario* s : {ls, rs}) RecordRenderFailure(out.VariantDir(*s), std::string("compare frames: ") + e.what());
    throw;
  }
}

// The picture series of paper figure `figure` for one variant, as a strip and overlaid: kSeriesInstants snapshots evenly
// over its first kSeriesSpan seconds, from the trajectory kept for phase_compare.png (the same samples whether the
// run is in memory or read back from its CSV, so the same bytes either way).
void WritePictureSeries(const ScenarioFolder& folder, const Scenario& s, const RenderKeep& keep, int figure) {
  const std::shared_ptr<const PreparedModel> model = PreparedModelOf(s);
  const StateTrajectory& traj = keep.phase;
  const double t0 = traj.time.front(), t1 = std::min(traj.time.back(), t0 + kSeriesSpan);
  const std::vector<double> times = SeriesTimes(t0, t1, kSeriesInstants);
  std::vector<std::string> labels;
  for (double t : times) labels.push_back(SeriesLabel(t));
  // a throw's run ends at T, the release its end-effector speed is maximised at (Eq. 13)
  if (s.optimal_control() && t1 == traj.time.back()) labels.back() += " (release)";
  const std::vector<Image> shots = SnapshotSeries(model->get(), traj, ViewOf(SpecOf(s), s, {}), times);
  WritePng(folder.PictureSeries(figure, s.variant), ComposeStrip(shots, labels), PngOptions::Figures());
  WritePng(folder.PictureOverlay(figure, s.variant), ComposeOverlay(shots, OverlayLabel(t0, t1)), PngOptions::Figures());
}

// A variant this batch did not run (resumed, or another shard's): its CSV read back, which
// gives exactly the recorded doubles, so the picture is the same bytes as from memory.
std::optional<RenderKeep> KeepFromOutputs(const OutputLayout& out, const Scenario& s) {
  const VariantFolder folder = out.VariantDir(s);
  for (const bool diverged : {false, true}) {
    const std::string csv = folder.Timeseries(diverged);
    if (!fs::exists(csv) || !fs::exists(folder.Metrics())) continue;
    RenderKeep keep;
    keep.valid = true;
    keep.source_file = s.source_file;
    keep.scenario = s.name;
    keep.variant = s.variant;
    const std::shared_ptr<const PreparedModel> m = PreparedModelOf(s);
    const Recording rec = ReadRecordingCsv(csv);
    StateTrajectory traj = TrajectoryFromRecording(m->get(), rec);
    keep.phase = Decimate(traj, kKeptSamples);
    if (SpecOf(s).layout == RenderLayout::kCompare) {  // compare frames (--render)
      keep.full = std::move(traj);
      keep.force = ForceOf(rec);
    }
    return keep;
  }
  return std::nullopt;
}

RenderKeep DrawRunRenders(const VariantFolder& folder, const VariantOutcome& outcome, const RenderRequest& request) {
  std::string video_note;
  const Scenario& s = outcome.scenario;
  const RenderSpec spec = SpecOf(s);
  const std::shared_ptr<const PreparedModel> model = PreparedModelOf(s);  // the run's own
  const mjModel* m = model->get();
  StateTrajectory traj = TrajectoryFromRecording(m, outcome.run.recording);
  CheckWritableFolder(folder.dir());

  // the run's own pictures, always: what the reproduction report links
  const Recording& rec = outcome.run.recording;
  const std::vector<std::string> slides = SlideJoints(m);
  WritePaperFigure(folder.PhasePortrait(), RunPhasePortrait(rec, s, slides), FigureFormat::kPng);
  WritePaperFigure(folder.EePath(), RunEePath(rec, s), FigureFormat::kPng);
  WritePaperFigure(folder.TimeseriesFigure(), RunTimeSeries(rec, s, slides), FigureFormat::kPng);

  if ((request.frames || request.video) && spec.layout == RenderLayout::kSingle) {
    FrameRenderer renderer(m, SettingsOf(spec));
    RenderView view(m, traj, ViewOf(spec, s, ForceOf(outcome.run.recording)));
    video_note = WriteSequence(folder.Frames(), folder.Video(), spec.fps, request, s.name + "/" + s.variant,
                               [&](const SequenceOptions& o) { return RenderFrames(renderer, view, o); });
  }

  RenderKeep keep;
  keep.valid = true;
  keep.source_file = s.source_file;
  keep.scenario = s.name;
  keep.variant = s.variant;
  keep.phase = Decimate(traj, kKeptSamples);
  const bool compared = spec.layout == RenderLayout::kCompare &&
                        std::find(spec.compare.begin(), spec.compare.end(), s.variant) != spec.compare.end();
  if ((request.frames || request.video) && compared) {
    keep.full = std::move(traj);
    keep.force = ForceOf(outcome.run.recording);
  }
  if (!video_note.empty()) keep.notes.push_back(video_note);
  return keep;
}

}  // namespace

RenderKeep WriteRunRenders(const VariantFolder& folder, const VariantOutcome& outcome,
                           const RenderRequest& request) {
  try {
    return DrawRunRenders(folder, outcome, request);
  } catch (const std::exception& e) {
    RecordRenderFailure(folder, e.what());
    throw;
  }
}

std::vector<std::string> WriteScenarioRenders(const OutputLayout& out, const std::vector<ScenarioFile>& files,
                                              const std::vector<RenderKeep>& kept, const RenderRequest& request,
                                              int jobs) {
  std::vector<std::function<std::vector<std::string>()>> tasks;
  std::deque<RenderKeep> from_disk;  // stable addresses for the tasks
  for (const ScenarioFile& file : files) {
    // this file's runs in file order; the figure needs every variant
    std::vector<const RenderKeep*> keeps;
    for (const Scenario& s : file.variants) {
      const RenderKeep* found = nullptr;
      for (const RenderKeep& k : kept) {
        if (k.valid && k.source_file == s.source_file && k.scenario == s.name && k.variant == s.variant) found = &k;
      }
      if (!found) {
        if (std::optional<RenderKeep> k = KeepFromOutputs(out, s)) found = &from_disk.emplace_back(std::move(*k));
      }
      if (found) keeps.push_back(found);
    }
    if (keeps.size() != file.variants.size() || keeps.empty()) continue;
    const ScenarioFolder folder = out.ScenarioDir(file.name);
    // a sweep's runs differ by their parameters, not as coupled vs uncoupled: sweep_*.png
    if (file.sweep.empty()) {
      tasks.push_back([=, &file] {
        WritePhaseCompare(folder, file, keeps);
        return std::vector<std::string>{};
      });
    }
    // the paper-layout figure, from the CSVs on disk (the same bytes whoever ran the variants)
    if (PaperFigureFor(file)) {
      tasks.push_back([&out, &file] {
        std::vector<std::string> notes;
        WritePaperFigures(out, file, &notes);
        return notes;
      });
    }

    // the paper's picture series the file declares in `report: figures:` (7, 11, 13), a strip
    // per variant; a sweep's points are not the paper's series
    for (const int figure : file.report.figures) {
      if (!IsPictureSeriesFigure(figure) || !file.sweep.empty()) continue;
      for (size_t v = 0; v < keeps.size(); ++v) {
        tasks.push_back([=, &file] {
          WritePictureSeries(folder, file.variants[v], *keeps[v], figure);
          return std::vector<std::string>{};
        });
      }
    }

    if (!request.frames && !request.video) continue;
    for (const Scenario& s : file.variants) {
      const RenderSpec spec = SpecOf(s);
      if (spec.layout != RenderLayout::kCompare) continue;
      // the first variant with the compare layout decides the pair and the settings
      const RenderKeep* left = nullptr;
      const RenderKeep* right = nullptr;
      for (const RenderKeep* k : keeps) {
        if (k->variant == spec.compare[0]) left = k;
        if (k->variant == spec.compare[1]) right = k;
      }
      if (left && right && left->full.Size() > 0 && right->full.Size() > 0) {
        tasks.push_back([=, &file] {
          const std::string note = WriteCompareFrames(out, folder, file, spec, *left, *right, request);
          return note.empty() ? std::vector<std::string>{} : std::vector<std::string>{note};
        });
      }
      break;
    }
  }

  // the pool's own threads, each with its GL context, dropped after its last task whatever
  // thread called; the first failed task's error is thrown, and a signal stops the drawing
  std::vector<std::vector<std::string>> task_notes(tasks.size());  // each task its own slot: no lock
  const size_t started = RunTasks(tasks.size(), jobs, [&](size_t i) { task_notes[i] = tasks[i](); }, ReleaseThreadRenderers);
  if (started < tasks.size()) ThrowIfInterrupted(" while drawing the scenario pictures");
  std::vector<std::string> notes;
  for (const std::vector<std::string>& n : task_notes) notes.insert(notes.end(), n.begin(), n.end());
  return notes;
}

std::vector<std::string> WriteScenarioRendersFromOutputs(const OutputLayout& out, const std::vector<ScenarioFile>& files,
                                                         int jobs) {
  return WriteScenarioRenders(out, files, {}, RenderRequest{}, jobs);
}

void ReleaseThreadRenderers() {
  GlContext::ReleaseThread();
}

}  // namespace xstiff
