// The files an MJCF model is read from: the file itself, then every file it pulls in with
// <include file="..."/>, recursively, in document order, each once. MuJoCo 2.2 resolves an
// include's path relative to the folder of the main file, also inside an included file, and so
// does this. What a run's outputs depend on besides the scenario (`batch --resume` hashes it,
// lib/output/provenance.cc).
//
// Mesh, texture, height-field and skin files named by <asset> elements are not listed: the
// shipped models have none.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

struct ModelFile {
  std::string name;   // the main file's file name, or the include's path as written
  std::string path;   // where it was read from
  bool found = false; // false: missing or unreadable (MuJoCo then refuses the model)
  std::string bytes;  // its content when found
};

// The main file first. Comments (<!-- -->) are skipped; a file included twice (MuJoCo refuses
// that) or that includes itself is listed once.
std::vector<ModelFile> ReadModelFiles(const std::string& path);

// The `file` attributes of the <include> elements of one MJCF text, in document order, XML
// entities (&amp; &lt; &gt; &quot; &apos;) decoded.
std::vector<std::string> IncludedFileNames(const std::string& xml);

}  // namespace xstiff
