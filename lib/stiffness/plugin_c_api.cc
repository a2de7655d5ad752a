// <xstiff/stiffness_c.h>: the C API over <xstiff/stiffness.h>. No exception crosses it: each
// becomes an XSTIFF_ERROR_* code and a message kept per thread for xstiff_last_error().
#include <xstiff/stiffness_c.h>
#include <xstiff/stiffness.h>

#include <string>

#include "common/errors.h"
#include "stiffness/model_custom_stiffness.h"
#include "stiffness/plugin_version.h"

namespace xstiff {
namespace {

thread_local std::string t_last_error;

int Fail(int code, const std::string& message) {
  t_last_error = message;
  return code;
}

}  // namespace

int AttachFromModelC(const mjModel* m, mjData* d, int runtime_version) {
  t_last_error.clear();
  try {
    CheckMujocoVersion(runtime_version);  // before reading m: its layout may not be ours
    if (!m || !d) return Fail(XSTIFF_ERROR_INTERNAL, "xstiff_attach: null model or data");
    const std::optional<StiffnessSpec> spec = StiffnessFromModel(m);
    if (!spec) return Fail(XSTIFF_ERROR_NO_STIFFNESS, "the model has no <custom> text xstiff_law: nothing to attach");
    AttachStiffness(m, d, *spec);
    return XSTIFF_OK;
  } catch (const MujocoVersionError& e) {
    return Fail(XSTIFF_ERROR_MUJOCO_VERSION, e.what());
  } catch (const InputError& e) {
    return Fail(XSTIFF_ERROR_INPUT, e.what());
  } catch (const std::exception& e) {
    return Fail(XSTIFF_ERROR_INTERNAL, e.what());
  } catch (...) {
    return Fail(XSTIFF_ERROR_INTERNAL, "xstiff_attach: unknown exception");
  }
}

}  // namespace xstiff

extern "C" {

int xstiff_attach(const mjModel* m, mjData* d) { return xstiff::AttachFromModelC(m, d, mj_version()); }

const char* xstiff_last_error(void) { return xstiff::t_last_error.c_str(); }

void xstiff_detach(const mjModel* m, mjData* d) { xstiff::DetachStiffness(m, d); }

const char* xstiff_version(void) { return xstiff::PluginVersion(); }

int xstiff_mujoco_version(void) { return xstiff::PluginMujocoVersion(); }

}  // extern "C"
