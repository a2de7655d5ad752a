// Reading a file the user named (a scenario, a model, a mesh) without trusting the path: it may
// be a FIFO or a device that blocks or never ends, a symlink loop, a folder, or huge. Every
// input file of xstiff is read through here, once, and the bytes are used from then on.
//
//   stat the path          refuse what is not a regular file before opening it (no device is
//                          ever opened, so opening has no side effect)
//   open O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY
//                          never blocks, even if the path was swapped for a FIFO since the stat
//   fstat the descriptor   the file actually opened is a regular file
//   read ≤ max_bytes + 1   the limit holds while reading: /proc files report size 0, and a
//                          file may grow while it is read
//
// Each refusal throws InputError (exit 2) naming the path, what the file was for and what it is.
#pragma once

#include <cstddef>
#include <string>

namespace xstiff {

enum class InputContent {
  kText,    // a NUL byte is refused with its line:column (it would truncate C strings)
  kBinary,  // any bytes (meshes, textures, height fields)
};

struct InputFileRequest {
  std::string path;
  std::string what = "input file";  // for messages: "scenario file", "model file", ...
  std::size_t max_bytes = 1 << 20;
  InputContent content = InputContent::kText;
};

// The file's bytes, or InputError "PATH: the model file is a FIFO (named pipe); expected a
// regular file", "PATH: the model file is 3.2 MB; the limit is 8 MiB", ...
std::string ReadInputFile(const InputFileRequest& request);

// InputError unless `path` is a usable file name: not empty, no NUL byte (a NUL would cut the
// name short when it reaches the system). `what` names the file for the message.
void CheckInputPath(const std::string& path, const std::string& what);

// "1.5 MiB", "12 bytes": sizes in messages.
std::string ByteSize(std::size_t bytes);

}  // namespace xstiff
