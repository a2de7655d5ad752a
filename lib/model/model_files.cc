#include "model/model_files.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>

namespace xstiff {
namespace {

namespace fs = std::filesystem;

bool IsSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::string DecodeEntities(const std::string& text) {
  static const std::pair<const char*, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    bool decoded = false;
    for (const auto& [entity, c] : kEntities) {
      const std::string e(entity);
      if (text.compare(i, e.size(), e) == 0) {
        out += c;
        i += e.size() - 1;
        decoded = true;
        break;
      }
    }
    if (!decoded) out += text[i];
  }
  return out;
}

// Reads the attributes of the tag whose name ends at `i`, up to its '>'; returns the position
// after it and appends the value of `file` to `names`.
size_t ReadAttributes(const std::string& xml, size_t i, std::vector<std::string>& names) {
  const size_t n = xml.size();
  while (i < n && xml[i] != '>') {
    if (IsSpace(xml[i]) || xml[i] == '/') {
      ++i;
      continue;
    }
    const size_t name_start = i;
    while (i < n && !IsSpace(xml[i]) && xml[i] != '=' && xml[i] != '/' && xml[i] != '>') ++i;
    const std::string name = xml.substr(name_start, i - name_start);
    while (i < n && IsSpace(xml[i])) ++i;
    if (i >= n || xml[i] != '=') continue;  // malformed: MuJoCo's parser reports it
    ++i;
    while (i < n && IsSpace(xml[i])) ++i;
    if (i >= n || (xml[i] != '"' && xml[i] != '\'')) continue;
    const char quote = xml[i++];
    const size_t value_end = xml.find(quote, i);
    if (value_end == std::string::npos) return n;
    if (name == "file") names.push_back(DecodeEntities(xml.substr(i, value_end - i)));
    i = value_end + 1;
  }
  return i;
}

ModelFile Read(const std::string& name, const fs::path& path) {
  ModelFile f;
  f.name = name;
  f.path = path.string();
  std::error_code ec;
  std::ifstream in(path, std::ios::binary);
  f.found = fs::is_regular_file(path, ec) && in;
  if (f.found) f.bytes.assign(std::istreambuf_iterator<char>(in), {});
  return f;
}

// `file` and then, depth first in document order, what it includes.
void Add(const fs::path& main_dir, ModelFile file, std::set<std::string>& seen, std::vector<ModelFile>& files) {
  const std::vector<std::string> includes = file.found ? IncludedFileNames(file.bytes) : std::vector<std::string>{};
  files.push_back(std::move(file));
  for (const std::string& name : includes) {
    const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : main_dir / name;
    if (!seen.insert(path.lexically_normal().string()).second) continue;
    Add(main_dir, Read(name, path), seen, files);
  }
}

}  // namespace

std::vector<std::string> IncludedFileNames(const std::string& xml) {
  std::vector<std::string> names;
  const std::string tag = "<include";
  size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = xml.find("-->", i + 4);
      if (i == std::string::npos) break;
      i += 3;
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = xml.find("]]>", i + 9);
      if (i == std::string::npos) break;
      i += 3;
    } else if (xml.compare(i, tag.size(), tag) == 0 && i + tag.size() < xml.size() &&
               (IsSpace(xml[i + tag.size()]) || xml[i + tag.size()] == '/' || xml[i + tag.size()] == '>')) {
      i = ReadAttributes(xml, i + tag.size(), names);
    } else {
      ++i;
    }
  }
  return names;
}

std::vector<ModelFile> ReadModelFiles(const std::string& path) {
  const fs::path main(path);
  std::set<std::string> seen = {main.lexically_normal().string()};
  std::vector<ModelFile> files;
  Add(main.parent_path(), Read(main.filename().string(), main), seen, files);
  return files;
}

}  // namespace xstiff
