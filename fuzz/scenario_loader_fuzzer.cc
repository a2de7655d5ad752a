// libFuzzer entry for the scenario loader: the bytes are a scenario file, parsed, merged and
// validated against its model exactly as `xstiff run` would before it writes anything.
// InputError is the loader's answer to bad input and so a normal outcome; any other exception
// escapes and libFuzzer reports it as a crash, as it does any sanitizer report or timeout.
// See docs/fuzzing.md.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/errors.h"
#include "common/mujoco_handlers.h"
#include "scenario/scenario.h"

namespace {

// The input poses as a file in scenarios/, so `model: ../models/double_pendulum.xml` resolves
// as it does for the shipped scenarios (scripts/fuzz.sh rewrites the seeds to match). It is
// never read or written: LoadScenarioText takes the bytes.
const std::string kVirtualPath = std::string(XSTIFF_SOURCE_DIR) + "/scenarios/fuzz_input.yaml";

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // MuJoCo's default warning handler writes MUJOCO_LOG.TXT into the working folder, and its
  // default error handler exits; the CLI's handlers print and throw instead.
  xstiff::InstallMujocoHandlers();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    xstiff::LoadScenarioText(bytes, kVirtualPath);
  } catch (const xstiff::InputError&) {
    // rejected with a message: what the loader is for
  }
  return 0;
}
