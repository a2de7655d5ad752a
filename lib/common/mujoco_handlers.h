// MuJoCo's default handlers exit the process on an error and write MUJOCO_LOG.TXT into the
// working folder on a warning. xstiff installs its own, once per process: an error becomes a
// RunError exception (x86-64 C code carries unwind tables, so it propagates), a warning goes to
// stderr. Divergence itself is detected per run from mjData's warning counters, not from here.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

void InstallMujocoHandlers();

// Collects the MuJoCo warnings raised on this thread while it lives, instead of printing them
// (model loading turns some into errors: "XML contains a 'NaN'"). Only with xstiff's handlers
// installed; captures nest, the innermost collects.
class MujocoWarningCapture {
 public:
  MujocoWarningCapture();
  ~MujocoWarningCapture();
  MujocoWarningCapture(const MujocoWarningCapture&) = delete;
  MujocoWarningCapture& operator=(const MujocoWarningCapture&) = delete;

  const std::vector<std::string>& Warnings() const { return warnings_; }
  // Prints the collected warnings as the handler would have.
  void Print() const;

 private:
  friend void CaptureMujocoWarning(const char* message);
  std::vector<std::string> warnings_;
  MujocoWarningCapture* outer_ = nullptr;
};

}  // namespace xstiff
