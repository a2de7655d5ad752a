// What no section parser can see, checked before any of them runs: the bytes of a scenario
// (no NUL, valid UTF-8), one YAML document per file, no key given twice in any mapping, and a
// bound on the work its aliases can ask for (nodes visited after expansion, nesting, list
// lengths). Every failure is an InputError "file:line:col: path: message".
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "scenario/yaml_reader.h"

namespace xstiff {

// Work bounds: a hand-written scenario has a few hundred nodes, nests five or six levels and
// its longest list is a sweep axis (at most kMaxRuns values).
constexpr size_t kMaxNodeVisits = 1000000;  // nodes after alias expansion
constexpr int kMaxNestingDepth = 64;
constexpr size_t kMaxListEntries = 10000;

// NUL bytes and bytes that are not UTF-8 (Latin-1 text, a binary file), with their line:column.
void CheckScenarioBytes(const std::string& bytes, const std::string& path);

// The scenario's text as UTF-8: bytes as they are, or a UTF-16 file (YAML allows it; Windows
// editors write it) with its byte-order mark (FF FE little-endian, FE FF big-endian) decoded.
// InputError at line:column for an odd byte count or an unpaired surrogate.
std::string ScenarioTextAsUtf8(const std::string& bytes, const std::string& path);

// The one document of the text; a syntax error, or a second document after `---`, is refused.
// An empty text gives a null node.
YAML::Node LoadOneDocument(const std::string& bytes, const std::string& path);

// Walks the whole tree as the loader will see it (aliases expanded): a key given twice in a
// mapping names both lines; more than kMaxNodeVisits nodes, kMaxNestingDepth levels or
// kMaxListEntries entries in a list is refused. Tells r where each null value's key is.
void CheckDocumentTree(YamlReader& r, const YAML::Node& root);

}  // namespace xstiff
