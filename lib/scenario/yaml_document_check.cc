#include "scenario/yaml_document_check.h"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "common/errors.h"

namespace xstiff {
namespace {

std::string At(const std::string& path, int line, int column) {
  return path + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// The length of the UTF-8 sequence at bytes[i], 0 if it is not one (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF).
size_t Utf8Length(const std::string& bytes, size_t i) {
  const auto byte = [&](size_t k) { return k < bytes.size() ? static_cast<unsigned char>(bytes[k]) : 0u; };
  const unsigned c = byte(i);
  const auto cont = [&](size_t k) { return (byte(k) & 0xC0) == 0x80; };
  if (c < 0x80) return 1;
  if (c >= 0xC2 && c <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    const unsigned c1 = byte(i + 1);
    if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 > 0x9F)) return 0;
    return cont(i + 1) && cont(i + 2) ? 3 : 0;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    const unsigned c1 = byte(i + 1);
    if ((c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 > 0x8F)) return 0;
    return cont(i + 1) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  }
  return 0;
}

// A document marker at the start of a line: `---` or `...`, alone or followed by a space.
bool IsDocumentMarker(const std::string& line) {
  if (line.compare(0, 3, "---") != 0 && line.compare(0, 3, "...") != 0) return false;
  return line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r';
}

// The line (1-based) of the marker that starts the second document: a `---` after content, or
// any content after a `...`; 0 if none is found (yaml-cpp then knows better).
int SecondDocumentLine(const std::string& bytes) {
  bool content = false;
  int line_no = 0;
  for (size_t start = 0; start < bytes.size();) {
    const size_t end = std::min(bytes.find('\n', start), bytes.size());
    const std::string line = bytes.substr(start, end - start);
    ++line_no;
    start = end + 1;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#' || line[0] == '%') continue;
    if (IsDocumentMarker(line)) {
      if (content) return line_no;
      if (line.compare(0, 3, "...") == 0) content = true;  // the first document ended
      continue;
    }
    content = true;
  }
  return 0;
}

// The key path of a node, as links to its parent: built into text only for an error, so that
// a walk of a million nodes allocates nothing for it.
struct PathLink {
  const PathLink* parent = nullptr;
  const std::string* key = nullptr;  // a mapping key, or
  size_t index = 0;                  // an index into a list

  std::string Text() const {
    std::string text = parent ? parent->Text() : "";
    if (key) {
      text += (text.empty() ? "" : ".") + *key;
    } else if (parent) {
      text += "[" + std::to_string(index) + "]";
    }
    // a path through a cycle is as long as the nesting limit
    return text.size() <= 80 ? text : text.substr(0, 80) + "...";
  }
};

class TreeCheck {
 public:
  explicit TreeCheck(YamlReader& r) : r_(r) {}

  void Walk(const YAML::Node& node, const PathLink& path, int depth) {
    if (++visits_ > kMaxNodeVisits) {
      r_.Fail(node, path.Text(), "the document expands to more than " + std::to_string(kMaxNodeVisits) +
                                     " nodes through its aliases (*name); a scenario needs a few hundred");
    }
    if (depth > kMaxNestingDepth) {
      r_.Fail(node, path.Text(), "nested more than " + std::to_string(kMaxNestingDepth) +
                                     " levels deep; does an alias (*name) refer to its own anchor?");
    }
    if (node.IsSequence()) {
      if (node.size() > kMaxListEntries) {
        r_.Fail(node, path.Text(), "a list of " + std::to_string(node.size()) + " entries; the limit is " +
                                       std::to_string(kMaxListEntries));
      }
      size_t i = 0;
      for (const YAML::Node& item : node) Walk(item, PathLink{&path, nullptr, i++}, depth + 1);
    } else if (node.IsMap()) {
      std::map<std::string, YAML::Mark> seen;  // key → where it was first given
      static const std::string kComplexKey = "?";
      for (const auto& item : node) {
        const std::string* key = &kComplexKey;
        if (item.first.IsScalar()) {
          const auto [it, first] = seen.emplace(item.first.Scalar(), item.first.Mark());
          key = &it->first;
          if (!first) {
            r_.Fail(item.first, PathLink{&path, key}.Text(),
                    "key given twice in one mapping (lines " + std::to_string(it->second.line + 1) + " and " +
                        std::to_string(item.first.Mark().line + 1) + "); give it once");
          }
        } else {
          Walk(item.first, path, depth + 1);
        }
        if (item.second.IsNull()) r_.NoteNullValue(item.second, item.first);
        Walk(item.second, PathLink{&path, key}, depth + 1);
      }
    }
  }

 private:
  YamlReader& r_;
  size_t visits_ = 0;
};

}  // namespace

std::string ScenarioTextAsUtf8(const std::string& bytes, const std::string& path) {
  if (bytes.size() < 2) return bytes;
  const unsigned char b0 = static_cast<unsigned char>(bytes[0]), b1 = static_cast<unsigned char>(bytes[1]);
  const bool little = b0 == 0xFF && b1 == 0xFE, big = b0 == 0xFE && b1 == 0xFF;
  if (!little && !big) return bytes;
  const char* order = little ? "UTF-16LE" : "UTF-16BE";
  if (bytes.size() % 2 != 0) {
    throw InputError(path + ": a " + std::string(order) + " file (byte-order mark) of an odd number of bytes; save it again");
  }
  auto unit = [&](size_t i) {
    const unsigned lo = static_cast<unsigned char>(bytes[i + (little ? 0 : 1)]);
    const unsigned hi = static_cast<unsigned char>(bytes[i + (little ? 1 : 0)]);
    return hi << 8 | lo;
  };
  std::string out;
  int line = 1, column = 1;
  for (size_t i = 2; i < bytes.size(); i += 2) {
    unsigned c = unit(i);
    if (c >= 0xD800 && c <= 0xDBFF && i + 2 < bytes.size() && unit(i + 2) >= 0xDC00 && unit(i + 2) <= 0xDFFF) {
      c = 0x10000 + ((c - 0xD800) << 10) + (unit(i + 2) - 0xDC00);  // a surrogate pair
      i += 2;
    } else if (c >= 0xD800 && c <= 0xDFFF) {
      throw InputError(At(path, line, column) + ": an unpaired UTF-16 surrogate in a " + order + " file; save it again");
    }
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | c >> 6);
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | c >> 12);
      out += static_cast<char>(0x80 | (c >> 6 & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | c >> 18);
      out += static_cast<char>(0x80 | (c >> 12 & 0x3F));
      out += static_cast<char>(0x80 | (c >> 6 & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return out;
}

void CheckScenarioBytes(const std::string& bytes, const std::string& path) {
  int line = 1, column = 1;
  for (size_t i = 0; i < bytes.size();) {
    if (bytes[i] == '\0') {
      throw InputError(At(path, line, column) + ": a NUL byte; a scenario is UTF-8 text");
    }
    const size_t n = Utf8Length(bytes, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(bytes[i]));
      throw InputError(At(path, line, column) + ": byte " + hex +
                       " is not UTF-8 (Latin-1 or binary?); save the scenario as UTF-8 text");
    }
    if (bytes[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

YAML::Node LoadOneDocument(const std::string& bytes, const std::string& path) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(bytes);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's own message for this is "bad file"
    throw InputError(At(path, e.mark.line + 1, e.mark.column + 1) +
                     ": YAML syntax error: nested too deeply for the YAML parser");
  } catch (const YAML::Exception& e) {
    throw InputError(At(path, e.mark.line + 1, e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  if (documents.empty()) return YAML::Node();
  if (documents.size() > 1) {
    const int line = SecondDocumentLine(bytes);
    const YAML::Mark mark = documents[1].Mark();
    const std::string where = line > 0 ? At(path, line, 1)
                              : mark.is_null() ? path
                                               : At(path, mark.line + 1, mark.column + 1);
    throw InputError(where + ": a second YAML document; a scenario file holds one (remove the '---' and what follows, "
                             "or use variants:)");
  }
  return documents.front();
}

void CheckDocumentTree(YamlReader& r, const YAML::Node& root) { TreeCheck(r).Walk(root, PathLink{}, 0); }

}  // namespace xstiff
