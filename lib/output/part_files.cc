#include "output/part_files.h"

#include <filesystem>

#include "common/errors.h"
#include "common/input_file.h"
#include "output/provenance.h"
#include "record/atomic_file.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

struct RunKey {
  std::string resolved_hash, inputs_hash;
};

RunKey KeyOf(const Scenario& s) { return {ResolvedHash(s), InputsHash(s)}; }

const char* PartName(const Scenario& s) {
  const char* name = KindOf(s).parts.name;
  XSTIFF_CHECK(name && *name);  // a kind made of parts names them
  return name;
}

std::string PartText(const RunKey& key, const char* name, int part, const PartResult& result) {
  nlohmann::ordered_json j;
  j["resolved_hash"] = key.resolved_hash;
  j["inputs_hash"] = key.inputs_hash;
  j[name] = part;
  for (const auto& item : result.items()) j[item.key()] = item.value();
  return j.dump() + "\n";
}

std::optional<PartResult> ReadPart(const std::string& path, const Scenario& s, const RunKey& key, int part) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  std::string text;
  try {
    // a 7-joint throw's start with N = 400 is about 1 MB of text
    text = ReadInputFile({path, "solved " + std::string(PartName(s)), std::size_t{64} << 20});
  } catch (const InputError&) {
    return std::nullopt;
  }
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, false);
  const char* name = PartName(s);
  if (!j.is_object() || j.value("resolved_hash", "") != key.resolved_hash ||
      j.value("inputs_hash", "") != key.inputs_hash || !j.contains(name) || !j[name].is_number_integer() ||
      j[name].get<long long>() != part) {
    return std::nullopt;
  }
  for (const char* own : {"resolved_hash", "inputs_hash"}) j.erase(own);
  j.erase(name);
  const RunParts& parts = KindOf(s).parts;
  if (parts.plausible && !parts.plausible(s, j)) return std::nullopt;
  return j;
}

}  // namespace

std::string PartFolder(const VariantFolder& folder, const Scenario& s) { return folder.Parts(PartName(s)); }

std::string PartFile(const VariantFolder& folder, const Scenario& s, int part) {
  return (fs::path(PartFolder(folder, s)) / (std::string(PartName(s)) + "_" + std::to_string(part) + ".json")).string();
}

void WritePartFile(const VariantFolder& folder, const Scenario& s, int part, const PartResult& result) {
  WriteFileAtomic(PartFile(folder, s, part), PartText(KeyOf(s), PartName(s), part, result));
}

std::optional<PartResult> ReadPartFile(const VariantFolder& folder, const Scenario& s, int part) {
  return ReadPart(PartFile(folder, s, part), s, KeyOf(s), part);
}

PartStore PartFileStore(const VariantFolder& folder, const Scenario& s, bool reuse) {
  const RunKey key = KeyOf(s);  // once per store, not per part
  const char* name = PartName(s);
  PartStore store;
  store.save = [folder, s, key, name](int part, const PartResult& result) {
    WriteFileAtomic(PartFile(folder, s, part), PartText(key, name, part, result));
  };
  if (reuse) store.load = [folder, s, key](int part) { return ReadPart(PartFile(folder, s, part), s, key, part); };
  return store;
}

void RemovePartFiles(const VariantFolder& folder, const Scenario& s) {
  if (KindOf(s).PartCount(s) == 0) return;
  std::error_code ignored;
  fs::remove_all(PartFolder(folder, s), ignored);
}

}  // namespace xstiff
