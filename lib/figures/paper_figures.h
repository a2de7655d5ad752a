// The paper-layout figures (docs/figures.md) composed from the runs' recordings: one per
// paper figure, in the paper's layout, as a PaperFigure (plot/paper_figure.h) in memory.
// Which runs they read, and where the files go, is output/'s (output/paper_figure_files.h).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "record/recording.h"
#include "plot/paper_figure.h"
#include "scenario/scenario.h"

namespace xstiff {

enum class PaperKind {
  kPhasePlots,      // Fig. 2: q_i against q̇_i, one panel per variant
  kJointPhases,     // Figs. 3|4, 5|6: the joints' phase plots and the end effector, per variant
  kEnergyTransfer,  // Figs. 7-8: q2 and q4 phase plots and each joint's energy over time
  kThrow,           // Figs. 10, 12: motor positions, link velocities, link energies, E_cross
  kSlingshot,       // §3.1: the drawn path and the released motion, per draw direction and pose
  kVariableStiffness,  // issue 30: per VSA design, s(t), u, q̇ and v_EE beside the fixed spring
};

struct PaperFigureSpec {
  std::vector<int> paper;             // the paper's figure numbers it shows (for the caption)
  std::string stem;                   // file name without extension: every panel
  PaperKind kind;
  std::vector<std::string> variants;  // side by side (a sweep: the base variants, each grid point)
  // the paper's figures of a combined stem drawn apart too (fig03_04: fig03, fig04), each
  // legible at one column's width; part k of BuildPaperFigure is parts[k - 1]
  std::vector<std::string> parts;
};

// The paper-layout figure `file` declares (`report: figures:`, a map entry: docs/figures.md),
// or none. What a file gets is its own declaration, never a rule on its name.
std::optional<PaperFigureSpec> PaperFigureFor(const ScenarioFile& file);

// A recorded column as a series; empty when the run or the column is missing.
std::vector<double> RecordedColumn(const Recording* r, const std::string& name);

// The joints a figure shows: the scenario's, else every joint recorded as q:<name>.
std::vector<std::string> FigureJoints(const ScenarioFile& file, const std::map<std::string, Recording>& runs);
// The same for one run (figures/run_pictures.h): its scenario's joints, else its recording's.
std::vector<std::string> FigureJoints(const Scenario& s, const Recording& run);

// The runs (variant names as in file.variants) the figure reads.
std::vector<const Scenario*> PaperFigureRuns(const PaperFigureSpec& spec, const ScenarioFile& file);

// Recordings by run (variant) name.
using RecordingsByRun = std::map<std::string, Recording>;

// The figure from the runs' recordings; a run or column that is missing leaves its panel empty.
// `part` 0: every panel (spec.stem); k ≥ 1: the panels of spec.parts[k - 1] alone.
PaperFigure BuildPaperFigure(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs,
                             int part = 0);

// The slingshot's figure (figures/slingshot_figure.cc), which BuildPaperFigure calls.
PaperFigure SlingshotFigure(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs);

// The variable-stiffness designs' figure (figures/vsa_figure.cc), which BuildPaperFigure calls.
PaperFigure VariableStiffnessFigure(const PaperFigureSpec& spec, const ScenarioFile& file, const RecordingsByRun& runs);

// The page width the scenario's `report: figure_width:` asks for, pt.
double PaperWidthPt(const ScenarioFile& file);

// The variant `name` of the figure (a sweep: its run at the first grid point), or nullptr.
const Scenario* PaperVariant(const ScenarioFile& file, const std::string& name);

}  // namespace xstiff
