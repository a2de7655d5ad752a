// libFuzzer entry for MJCF models: the bytes are a model file, read and compiled exactly as
// `xstiff modes MODEL` and a scenario's `model:` read one (LoadModel: the safe reader, the
// include and asset walk, the element budget, MuJoCo's compiler, the finite-value and joint
// checks), then the eigenmodes of `modes` with a coupled and a diagonal stiffness, with and
// without the gravity stiffness. InputError is the answer to bad input and so a normal outcome;
// any other exception escapes and libFuzzer reports it as a crash, as it does any sanitizer
// report, abort (XSTIFF_CHECK) or timeout. See docs/fuzzing.md.
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "dynamics/modes.h"
#include "common/errors.h"
#include "common/mujoco_handlers.h"
#include "model/model.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_builder.h"

namespace {

namespace fs = std::filesystem;

// A folder of this process, made once, holding the input as model.xml beside the files an
// input may bring in (fuzz/mjcf.dict names them): a small include, an OBJ mesh, a PNG texture,
// a FIFO and a symlink loop. The last two must be refused before MuJoCo opens them (a FIFO
// would block it: a timeout).
std::string g_folder;
std::string g_model;

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

void MakeFolder() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/xstiff_mjcf_fuzz_XXXXXX";
  if (!::mkdtemp(pattern.data())) {
    std::perror("mjcf_model_fuzzer: mkdtemp");
    std::abort();
  }
  g_folder = pattern;
  g_model = g_folder + "/model.xml";
  WriteFile(g_folder + "/inc.xml",
            "<mujoco><worldbody><body name=\"inc\" pos=\"0 0 -1\"><joint name=\"inc_hinge\" axis=\"0 1 0\"/>"
            "<geom size=\"0.05\" mass=\"1\"/></body></worldbody></mujoco>\n");
  WriteFile(g_folder + "/a.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
  // a 1 x 1 RGB PNG
  static const unsigned char kPng[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52, 0x00, 0x00, 0x00,
      0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x02, 0x00, 0x00, 0x00, 0x90, 0x77, 0x53, 0xde, 0x00, 0x00, 0x00, 0x0c, 0x49,
      0x44, 0x41, 0x54, 0x08, 0xd7, 0x63, 0xf8, 0xcf, 0xc0, 0x00, 0x00, 0x03, 0x01, 0x01, 0x00, 0x18, 0xdd, 0x8d, 0xb0,
      0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  WriteFile(g_folder + "/t.png", std::string(reinterpret_cast<const char*>(kPng), sizeof kPng));
  ::mkfifo((g_folder + "/fifo").c_str(), 0600);
  std::error_code ec;
  fs::create_symlink("loop", g_folder + "/loop", ec);
}

// What `xstiff modes` computes for one law: K (plus G with --gravity) against M.
void Modes(const mjModel* m, const xstiff::StiffnessSpec& spec, bool gravity) {
  const std::vector<double> q0(m->qpos0, m->qpos0 + m->nq);
  const xstiff::BuiltStiffness built = xstiff::BuildStiffness(m, spec, q0);
  const Eigen::MatrixXd K = gravity ? Eigen::MatrixXd(built.K_ref + built.G_ref) : built.K_ref;
  xstiff::SolveModes(K, built.M_ref);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // MuJoCo's default warning handler writes MUJOCO_LOG.TXT into the working folder, and its
  // default error handler exits; the CLI's handlers print and throw instead.
  xstiff::InstallMujocoHandlers();
  MakeFolder();
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(g_folder, ec);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  WriteFile(g_model, std::string(reinterpret_cast<const char*>(data), size));
  xstiff::ModelPtr m;
  try {
    m = xstiff::LoadModel(g_model);
  } catch (const xstiff::InputError&) {
    return 0;  // rejected with a message: what the reader is for
  }
  // `modes --stiffness scaled_inertia --lambda 50` (K = λ·M(q0), coupled) and
  // `modes --stiffness diagonal --k 50`, each also with --gravity
  xstiff::StiffnessSpec coupled;
  coupled.law = "scaled_inertia";
  xstiff::ScaledInertiaParams p;
  p.lambda = 50;
  coupled.params = p;
  xstiff::StiffnessSpec diagonal;
  diagonal.law = "diagonal";
  xstiff::DiagonalParams d;
  d.k = {50};
  diagonal.params = d;
  for (const xstiff::StiffnessSpec* spec : {&coupled, &diagonal}) {
    for (bool gravity : {false, true}) {
      try {
        Modes(m.get(), *spec, gravity);
      } catch (const xstiff::InputError&) {
        // e.g. M not positive definite at q0: `modes` exits 2 with the message
      }
    }
  }
  return 0;
}
