// The files an MJCF model brings in, found and read before MuJoCo sees the model, so that a
// FIFO, a device, a symlink loop or a huge file among them is refused with the file, line and
// attribute that named it, instead of blocking or exhausting MuJoCo's loader.
//
// Paths are resolved as MuJoCo 2.2.2 resolves them (seen with strace; tests/e2e/mjcf_files_test.cc):
//   <include file=F>            model folder + F, always (also in an included file, also for
//                               an absolute F); MuJoCo includes each path once
//   <mesh|hfield|skin file=F>   F if it starts with '/' or '\', else
//                               [model folder +] compiler meshdir [+ '/'] + F
//   <texture file|fileright|fileleft|fileup|filedown|filefront|fileback=F>
//                               the same with compiler texturedir
//   <compiler strippath="true"> asset names lose their folders first; the last <compiler>
//                               that sets an attribute wins (includes are expanded first)
// The model folder is the model path up to its last '/'. 2.2.2 has no compiler assetdir.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace xstiff {

// Limits: a hand-made or exported MJCF with inline data is well under these; more means a
// wrong file, or an attempt to exhaust memory (an include DAG counts every expansion).
constexpr std::size_t kMaxMjcfXmlBytes = 16u << 20;     // each XML file
constexpr std::size_t kMaxMjcfAssetBytes = 64u << 20;   // each mesh, texture, height field, skin
constexpr std::size_t kMaxMjcfTotalBytes = 256u << 20;  // all files, includes counted per expansion
constexpr int kMaxMjcfFiles = 1000;                     // MuJoCo's VFS holds 2000

struct MjcfFile {
  std::string path;       // as MuJoCo would open it
  std::string bytes;
  bool xml = false;       // the model file or an include
  std::string reference;  // "FILE:LINE:COLUMN: mesh file='x.stl'"; empty for the model file
};

// The model file first, then every file it brings in (each path once), read with
// ReadInputFile. InputError for the model file as "PATH: the model file is ...", for a file it
// brings in as "FILE:LINE:COLUMN: mesh file='x.stl': RESOLVED: the mesh file is ...".
std::vector<MjcfFile> ReadMjcfFiles(const std::string& model_path);

// The same for a model file held in memory (`xstiff adapt`'s result before it is written):
// `model_bytes` stand for the file at `model_path`, which is not read; what they bring in is.
std::vector<MjcfFile> ReadMjcfFilesOf(const std::string& model_path, const std::string& model_bytes);

// The file names of `mtllib` lines of a Wavefront OBJ file (MuJoCo's OBJ reader opens them
// from the OBJ's folder when it reads the OBJ from disk).
std::vector<std::string> ObjMaterialLibraries(const std::string& obj_bytes);

// Everything after the last '/' or '\' (the name MuJoCo's VFS keys a file by).
std::string FileNameOf(const std::string& path);

}  // namespace xstiff
