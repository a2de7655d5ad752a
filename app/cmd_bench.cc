// xstiff bench: the stiffness plugin's cost as a ratio against a bare MuJoCo step measured in
// the same run (interleaved blocks, median of repeats: single timings swing ±30 % here).
// xstiff bench --load N: a sweep of N short runs through RunBatch instead (bench_load.h).
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <chrono>
#include <iomanip>
#include <iostream>

#include "bench_load.h"
#include "commands.h"
#include "common/errors.h"
#include "model/model.h"
#include "output/variant_outputs.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff::cli {
namespace {

struct Config {
  std::string name;
  StiffnessSpec spec;  // law "bare" = no callback installed at all
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Seconds per step for `steps` RK4 steps from a state that keeps moving.
double TimeSteps(const mjModel* m, mjData* d, const PassiveForceSet* forces, int steps) {
  mj_resetData(m, d);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 1.0;
  const auto start = std::chrono::steady_clock::now();
  if (forces) {
    ScopedPassiveBinding bind(*forces);
    for (int s = 0; s < steps; ++s) mj_step(m, d);
  } else {
    for (int s = 0; s < steps; ++s) mj_step(m, d);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps;
}

// Seconds for the callback work of one RK4 step (4 stages) applied on its own to a forwarded
// state: the plugin's cost without the change of motion it causes, which also changes a step's
// cost (a free arm and a sprung arm visit different states).
double TimeCallbackStages(const mjModel* m, mjData* d, const PassiveForceSet& forces, int steps) {
  mj_resetData(m, d);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 1.0;
  mj_forward(m, d);
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < 4 * steps; ++s) forces.Apply(m, d);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / steps;
}

void BenchModel(const std::string& path, int steps, int repeats) {
  ModelPtr m = LoadModel(path);
  m->opt.integrator = mjINT_RK4;
  DataPtr d = MakeData(m.get());
  std::vector<Config> configs(5);
  configs[0].name = "bare RK4 step";
  configs[0].spec.law = "bare";
  configs[4].name = "none (dispatch only)";
  configs[4].spec.law = "none";
  configs[1].name = "diagonal";
  configs[1].spec.law = "diagonal";
  configs[1].spec.params = DiagonalParams{{50}};
  configs[2].name = "scaled_inertia fixed";
  configs[2].spec.law = "scaled_inertia";
  configs[2].spec.params = ScaledInertiaParams{50, StiffnessMode::kFixed};
  configs[3] = configs[2];
  configs[3].name = "scaled_inertia configuration";
  configs[3].spec.params = ScaledInertiaParams{50, StiffnessMode::kConfiguration};

  std::vector<std::unique_ptr<PassiveForceSet>> sets;
  const std::vector<double> q0(m->qpos0, m->qpos0 + m->nq);
  for (const Config& c : configs) {
    if (c.spec.law == "bare") {
      sets.push_back(nullptr);
      continue;
    }
    auto set = std::make_unique<PassiveForceSet>(m.get(), d.get());
    set->Push(MakeSpringForce(m.get(), BuildStiffness(m.get(), c.spec, q0)));
    sets.push_back(std::move(set));
  }
  InstallPassiveCallback();
  std::vector<std::vector<double>> times(configs.size()), callback(configs.size());
  for (int r = 0; r < repeats; ++r) {
    for (size_t c = 0; c < configs.size(); ++c) {
      // the bare step runs with no callback at all, as MuJoCo does without xstiff
      const mjfGeneric installed = mjcb_passive;
      if (!sets[c]) mjcb_passive = nullptr;
      times[c].push_back(TimeSteps(m.get(), d.get(), sets[c].get(), steps));
      mjcb_passive = installed;
      callback[c].push_back(sets[c] ? TimeCallbackStages(m.get(), d.get(), *sets[c], steps) : 0.0);
    }
  }
  std::cout << path << " (nv = " << m->nv << "), " << steps << " steps x " << repeats
            << " interleaved repeats; ratio = median of per-repeat ratios to the bare step\n";
  for (size_t c = 0; c < configs.size(); ++c) {
    // paired ratios cancel load changes that span a repeat (other processes on 2 cores)
    std::vector<double> ratios, callback_share;
    for (int r = 0; r < repeats; ++r) {
      ratios.push_back(times[c][r] / times[0][r]);
      callback_share.push_back(1 + callback[c][r] / times[0][r]);
    }
    std::cout << "  " << std::left << std::setw(30) << configs[c].name << std::right << std::fixed
              << std::setprecision(3) << std::setw(8) << Median(times[c]) * 1e6 << " us/step   step x"
              << std::setprecision(3) << Median(ratios) << "   bare + 4 callbacks x" << Median(callback_share) << "\n"
              << std::defaultfloat;
  }
}

}  // namespace

Command AddBench(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "time the stiffness plugin against a bare MuJoCo RK4 step, and a CLI run");
  auto models = std::make_shared<std::vector<std::string>>(
      std::vector<std::string>{"models/double_pendulum.xml", "models/seven_dof_arm.xml"});
  auto steps = std::make_shared<int>(2000);
  auto repeats = std::make_shared<int>(101);
  auto scenario = std::make_shared<std::string>("scenarios/fig02_free_oscillation.yaml");
  cmd->add_option("--model", *models, "models to step");
  cmd->add_option("--steps", *steps, "steps per timing block")->check(CLI::Range(1, 100000000));
  cmd->add_option("--repeats", *repeats, "interleaved repeats")->check(CLI::Range(1, 100000));
  cmd->add_option("--scenario", *scenario, "scenario timed end to end (run + metrics + CSV text)");
  auto load = std::make_shared<LoadBenchOptions>();
  load->runs = 0;
  cmd->add_option("--load", load->runs, "instead: N short runs through batch, memory/fds/GL contexts per chunk")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--chunks", load->chunks, "--load: RunBatch chunks (default 10)")->check(CLI::Range(1, 10000));
  cmd->add_option("--jobs", load->jobs, "--load: worker threads (default: all cores)")->check(kJobsRange);
  cmd->add_flag("--render", load->render, "--load: every run also writes 160x120 video frames");
  return [=] {
    if (load->runs > 0) return RunLoadBench(*load);
    for (const std::string& model : *models) BenchModel(model, *steps, *repeats);
    const ScenarioFile file = LoadScenarioFile(*scenario);
    const std::string out = (std::filesystem::temp_directory_path() / ("xstiff_bench_" + std::to_string(::getpid())))
                                .string();
    for (const Scenario& s : file.variants) {
      const auto start = std::chrono::steady_clock::now();
      const VariantOutcome o = RunVariant(s);
      WriteVariantOutputs(VariantFolder(out + "/" + s.variant), o);  // a scratch folder, removed below
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << "run " << file.name << "/" << s.variant << ": " << s.duration << " s simulated at "
                << 1 / s.timestep << " Hz in " << std::fixed << std::setprecision(3) << wall
                << " s wall (simulation, metrics, CSV and JSON written)\n"
                << std::defaultfloat;
    }
    std::filesystem::remove_all(out);
    return 0;
  };
}

}  // namespace xstiff::cli
