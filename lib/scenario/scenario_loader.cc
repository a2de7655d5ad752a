// Reads a scenario file, merges each variant over the base, expands the sweep grid, and hands
// every resulting document to ParseVariant (variant_parser.cc): the one place where YAML
// becomes a Scenario. A resolved scenario (the scenario.yaml written beside each run) loads
// here too, as a file of one variant.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <sstream>

#include "common/errors.h"
#include "scenario/scenario_model.h"
#include "common/input_file.h"
#include "scenario/folder_names.h"
#include "scenario/report_section.h"
#include "scenario/scenario.h"
#include "scenario/sweep_section.h"
#include "scenario/variant_parser.h"
#include "scenario/yaml_document_check.h"
#include "scenario/yaml_reader.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// Keys of the file around its variants; the resolved-scenario keys are what
// ResolvedScenarioYaml adds (scenario.h).
const std::vector<std::string> kFileKeys = {"name", "variants", "sweep", "report"};
const std::vector<std::string> kResolvedKeys = {"variant", "source_file", "source_hash"};

std::vector<std::string> TopKeys() {
  std::vector<std::string> keys = kFileKeys;
  keys.insert(keys.end(), VariantKeys().begin(), VariantKeys().end());
  keys.insert(keys.end(), kResolvedKeys.begin(), kResolvedKeys.end());
  return keys;
}

bool IsVariantKey(const std::string& key) {
  return std::find(VariantKeys().begin(), VariantKeys().end(), key) != VariantKeys().end();
}

const std::regex kSafeName("[A-Za-z0-9_.-]+");  // names output folders
const std::regex kRunName("[A-Za-z0-9_.+=-]+");  // a variant at a sweep point: c_lambda=10_T=0.5

// Scenarios nest a few levels; yaml-cpp stops text nested 2000 deep, but an alias inside its
// own anchor (`&a {x: *a}`) is a cycle, endlessly deep, and merging two would never end.
constexpr int kMaxMergeDepth = 64;

// The key node of `key` in map `over` if it has it, else `fallback`.
YAML::Node KeyNode(const YAML::Node& over, const std::string& key, const YAML::Node& fallback) {
  for (const auto& item : over) {
    if (item.first.Scalar() == key) return item.first;
  }
  return fallback;
}

// Names become path components (output folders): a safe character set, and not `.`, `..` or
// any other name of dots alone, which a path resolves to the folder itself or its parent.
bool IsFolderName(const std::string& name, const std::regex& allowed) {
  return std::regex_match(name, allowed) && name.find_first_not_of('.') != std::string::npos;
}

// The checks of a name that becomes an output folder, at its node: the character set (IsFolderName),
// then FolderNameProblem (length, xstiff's own file names).
void CheckFolderName(const YamlReader& r, const YAML::Node& node, const std::string& path, const std::string& name,
                     const std::regex& allowed, const char* expected) {
  if (!IsFolderName(name, allowed)) r.Fail(node, path, expected);
  if (const std::string problem = FolderNameProblem(name); !problem.empty()) r.Fail(node, path, problem);
}

const char* const kSafeNameText = "expected letters, digits, '_', '-' or '.', not dots alone (it names the output folder)";

// Deep merge of variant `over` onto `base`. A mapping that sets `law` replaces the base
// mapping whole: a different law has different keys. Nodes are shared, not cloned, so every
// key and value keeps its line and column (a key the variant sets, the variant's). path: the
// variant's, for the error.
YAML::Node Merge(const YamlReader& r, const YAML::Node& base, const YAML::Node& over, const std::string& path,
                 int depth = 0) {
  if (!base.IsMap() || !over.IsMap() || over["law"]) return over;
  if (depth == kMaxMergeDepth) {
    r.Fail(over, path, "nested more than " + std::to_string(kMaxMergeDepth) +
                           " levels deep where merged over the base; does an alias (*name) refer to its own anchor?");
  }
  YAML::Node out(YAML::NodeType::Map);
  r.NoteOrigin(out, over);  // an error about the merged mapping points at the variant's
  // no key is given twice in a mapping (CheckDocumentTree)
  for (const auto& item : base) {
    const std::string key = item.first.Scalar();
    if (over[key]) {
      out.force_insert(KeyNode(over, key, item.first), Merge(r, item.second, over[key], path, depth + 1));
    } else {
      out.force_insert(item.first, item.second);
    }
  }
  for (const auto& item : over) {
    if (!base[item.first.Scalar()]) out.force_insert(item.first, item.second);
  }
  return out;
}

// `doc` with the values of grid point `point` from axis `a` on. Built by returning new
// handles, never by assigning one: a yaml-cpp assignment rebinds the node shared with `doc`.
YAML::Node DocumentAt(const YamlReader& r, const YAML::Node& doc, const std::string& variant,
                      const std::vector<SweepAxisNodes>& axes, const std::vector<size_t>& point, size_t a) {
  if (a == axes.size()) return doc;
  const YAML::Node& value = axes[a].values[point[a]];
  return DocumentAt(r, WithValueAt(r, doc, axes[a].PathFor(variant), value, value), variant, axes, point, a + 1);
}

// a hand-written scenario is a few kB; megabytes mean a wrong file, and would be copied into
// every output's provenance
constexpr std::uintmax_t kMaxBytes = 1 << 20;

void RejectOversized(const std::string& path, std::uintmax_t size) {
  if (size > kMaxBytes) {
    throw InputError(path + ": the scenario file is " + std::to_string(size) + " bytes; the limit is 1 MiB");
  }
}

// Each run's model, prepared once here and shared by the variants that prepare it alike (a
// sweep over λ runs on one model), so no run compiles it again (scenario_model.h). At most
// kMaxPreparedModels distinct ones are kept per file: past that (a sweep over the timestep
// with thousands of points) a run prepares its own, once, when it runs.
void AttachPreparedModels(ScenarioFile& file) {
  constexpr size_t kMaxPreparedModels = 64;  // the shipped files need at most 8
  std::map<std::string, std::shared_ptr<const PreparedModel>> prepared;
  for (Scenario& s : file.variants) {
    const std::string key = PreparationKey(s);
    auto it = prepared.find(key);
    if (it == prepared.end()) {
      if (prepared.size() >= kMaxPreparedModels) continue;
      it = prepared.emplace(key, PrepareRunModel(s)).first;
    }
    s.prepared = it->second;
  }
}

// The scenario file, through the one safe reader (common/input_file.h: no FIFO, device or
// folder is opened, the limit holds while reading); a size known beforehand is refused in the
// words of RejectOversized, before any byte is read.
std::string ReadFile(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::is_regular_file(path, ec) ? fs::file_size(path, ec) : 0;
  if (!ec) RejectOversized(path, size);
  return ReadInputFile({path, "scenario file", kMaxBytes, InputContent::kBinary});  // NULs: CheckScenarioBytes
}

// A resolved scenario (it has `source_file:`) is one run written out whole by
// ResolvedScenarioYaml: its `variant:` names the run and its source is the file it came from.
// Its paths were resolved at load time, relative to the working folder, as source_file is, so
// they resolve from the working folder again. Returns whether root is one.
bool ParseResolvedKeys(const YamlReader& r, const YAML::Node& root, Scenario& defaults) {
  if (!root["source_file"]) {
    for (const std::string& key : kResolvedKeys) {
      if (root[key]) r.Fail(root[key], key, "only in a resolved scenario (one that has source_file:, as written beside each run)");
    }
    return false;
  }
  for (const char* key : {"variants", "sweep"}) {
    if (root[key]) {
      r.Fail(root[key], key, "a resolved scenario (it has source_file:) is one run; variants and sweeps belong in its source file");
    }
  }
  defaults.source_file = r.String(root["source_file"], "source_file");
  if (root["source_hash"]) defaults.source_hash = r.String(root["source_hash"], "source_hash");
  if (root["variant"]) {
    defaults.variant = r.String(root["variant"], "variant");
    CheckFolderName(r, root["variant"], "variant", defaults.variant, kRunName,
                    "expected letters, digits, '_', '-', '.', '+' or '=', not dots alone (it names the output folder)");
  }
  defaults.base_variant = defaults.variant;
  return true;
}


// The scenario in root: its name, the variants merged over the base, the sweep grid expanded,
// each run parsed; then the report section, which names runs.
ScenarioFile ParseScenarioFile(YamlReader& r, const YAML::Node& root, const std::string& bytes,
                               const std::string& path) {
  CheckDocumentTree(r, root);  // duplicate keys, alias bombs: before anything reads the tree
  r.RejectUnknownKeys(root, "", TopKeys());

  ScenarioFile file;
  file.path = path;
  file.hash = HashHex(bytes);
  file.name = root["name"] ? r.String(root["name"], "name") : fs::path(path).stem().string();
  CheckFolderName(r, root["name"] ? root["name"] : YAML::Node(), "name", file.name, kSafeName, kSafeNameText);

  Scenario defaults;
  defaults.name = file.name;
  defaults.source_file = path;
  defaults.source_hash = file.hash;
  const bool resolved = ParseResolvedKeys(r, root, defaults);

  // the keys themselves are shared too (force_insert), so that an error about a key can point at it
  YAML::Node base(YAML::NodeType::Map);
  for (const auto& item : root) {
    if (IsVariantKey(item.first.Scalar())) base.force_insert(item.first, item.second);
  }
  // the variants' names, checked and counted before any is merged
  const YAML::Node variants = root["variants"];
  std::vector<std::string> variant_names = {defaults.variant};
  if (variants) {
    r.RequireMap(variants, "variants");
    if (variants.size() == 0) r.Fail(variants, "variants", "expected at least one variant");
    if (variants.size() > kMaxRuns) {
      r.Fail(r.KeyOf(root, "variants"), "variants", std::to_string(variants.size()) + " variants; a file runs at most " +
                                                        std::to_string(kMaxRuns) + "; split it over several files");
    }
    variant_names.clear();
    for (const auto& item : variants) {
      const std::string name = r.String(item.first, "variants");
      CheckFolderName(r, item.first, "variants." + name, name, kSafeName, kSafeNameText);
      variant_names.push_back(name);
    }
  }
  file.base_variants = variant_names;
  // the grid's size (variants x values per axis) is checked here, before any run is built
  std::vector<SweepAxisNodes> axes;
  if (root["sweep"]) axes = ParseSweepSection(r, root["sweep"], file.base_variants, VariantKeys());
  for (const SweepAxisNodes& axis : axes) file.sweep.push_back(axis.axis);

  // a resolved run's render.compare names variants of its source, not of this file
  const VariantContext context{r, resolved ? "" : fs::path(path).parent_path().string(),
                               resolved ? std::vector<std::string>{} : variant_names, resolved,
                               fs::path(path).parent_path().string()};

  // the variants as written: (name, document merged over the base)
  std::vector<std::pair<std::string, YAML::Node>> documents;
  if (!variants) {
    documents.emplace_back(defaults.variant, base);
  } else {
    for (const auto& item : variants) {
      const std::string name = item.first.Scalar();
      if (!item.second.IsNull()) r.RejectUnknownKeys(item.second, "variants." + name, VariantKeys());
      documents.emplace_back(name, item.second.IsNull() ? base : Merge(r, base, item.second, "variants." + name));
    }
  }

  const std::vector<std::vector<size_t>> grid = SweepGrid(axes);  // one empty point without a sweep
  auto parse_point = [&](const std::string& name, const YAML::Node& doc, const std::vector<size_t>& point,
                         std::vector<std::string>* metrics) {
    Scenario s = defaults;
    s.base_variant = name;
    for (size_t a = 0; a < axes.size(); ++a) {
      s.sweep.push_back({axes[a].axis.name, axes[a].axis.labels[point[a]], axes[a].axis.values[point[a]]});
    }
    s.variant = s.sweep.empty() ? name : SweepRunName(name, SweepPointLabel(s.sweep));
    if (!s.sweep.empty()) {
      // the run's folder: variant, axes and labels together (each alone was checked where written)
      if (const std::string problem = FolderNameProblem(s.variant); !problem.empty()) {
        r.Fail(r.KeyOf(root, "sweep"), "sweep", "the run name '" + s.variant.substr(0, 60) +
                                                    (s.variant.size() > 60 ? "..." : "") + "' of variant '" + name +
                                                    "' at a grid point: " + problem + "; shorten the axis names or labels");
      }
    }
    const size_t origins = r.OriginCount();
    Scenario parsed = ParseVariant(context, DocumentAt(r, doc, name, axes, point, 0), s, metrics);
    r.ForgetOriginsSince(origins);  // the point's document is not needed once its run is parsed
    return parsed;
  };
  // A bad value anywhere on an axis fails within the first Σ axis lengths points, not after
  // thousands of good ones (a 100 x 100 grid with one bad value 68th on the first axis took
  // 6,700 points, ~20 s, to fail): every value of every axis is tried once first, the others
  // at their first value. Every point is a grid point, so an error names a real run.
  if (grid.size() > 1) {
    for (const auto& [name, doc] : documents) {
      parse_point(name, doc, std::vector<size_t>(axes.size(), 0), nullptr);  // the grid's first point first
      for (size_t a = 0; a < axes.size(); ++a) {
        for (size_t v = 1; v < axes[a].values.size(); ++v) {
          std::vector<size_t> point(axes.size(), 0);
          point[a] = v;
          parse_point(name, doc, point, nullptr);
        }
      }
    }
  }
  std::vector<std::vector<std::string>> metric_names;  // per run, the metrics it reports
  for (const auto& [name, doc] : documents) {
    for (const std::vector<size_t>& point : grid) {
      metric_names.emplace_back();
      file.variants.push_back(parse_point(name, doc, point, &metric_names.back()));
    }
  }
  if (root["report"]) file.report = ParseReportSection(r, root["report"], file, metric_names);
  AttachPreparedModels(file);
  return file;
}

}  // namespace

std::string HashHex(const std::string& bytes) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

ScenarioFile LoadScenarioFile(const std::string& path) { return LoadScenarioText(ReadFile(path), path); }

ScenarioFile LoadScenarioText(const std::string& raw, const std::string& path) {
  RejectOversized(path, raw.size());  // again here: text may not come from a file
  const std::string bytes = ScenarioTextAsUtf8(raw, path);  // a UTF-8 file: the same bytes (and hash)
  CheckScenarioBytes(bytes, path);
  YamlReader r(path);
  const YAML::Node root = LoadOneDocument(bytes, path);
  if (!root || root.IsNull()) throw InputError(path + ": the scenario file is empty");
  try {
    return ParseScenarioFile(r, root, bytes, path);
  } catch (const YAML::Exception& e) {
    // a node read in a way its type does not allow: a loader bug, but still the user's file
    const std::string where =
        e.mark.is_null() ? path : path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw InputError(where + ": unexpected YAML structure: " + e.msg);
  }
}

}  // namespace xstiff
