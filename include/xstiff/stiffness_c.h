/* The xstiff stiffness plugin's C API, for C programs and other languages' FFI
   (docs/stiffness.md, "Use the plugin in your own program"). The stiffness comes from the
   model's MJCF <custom> xstiff_* fields; q_ref defaults to d->qpos at the time of the call.
   After xstiff_attach, plain mj_step adds the spring force. An mjcb_passive installed before is
   kept and runs first. */
#ifndef XSTIFF_STIFFNESS_C_H_
#define XSTIFF_STIFFNESS_C_H_

#include <mujoco/mujoco.h>

#ifdef __cplusplus
extern "C" {
#endif

/* xstiff_attach's results */
#define XSTIFF_OK 0
#define XSTIFF_ERROR_NO_STIFFNESS 1   /* the model has no <custom> text xstiff_law */
#define XSTIFF_ERROR_INPUT 2          /* a <custom> field is missing or wrong, or K fails its check */
#define XSTIFF_ERROR_MUJOCO_VERSION 3 /* mj_version() is not the MuJoCo xstiff was built against */
#define XSTIFF_ERROR_INTERNAL 4       /* a null argument or an unexpected failure */

/* Attaches the model's stiffness to (m, d); replaces one attached before. 0 or an error code. */
int xstiff_attach(const mjModel* m, mjData* d);

/* What the last failed xstiff_attach on this thread said; "" if none. */
const char* xstiff_last_error(void);

/* Removes the stiffness attached to (m, d), if any. Call it before mj_deleteData. */
void xstiff_detach(const mjModel* m, mjData* d);

const char* xstiff_version(void);    /* the package version, e.g. "0.1.0" */
int xstiff_mujoco_version(void);     /* mjVERSION_HEADER it was built against, e.g. 222 */

#ifdef __cplusplus
}
#endif

#endif /* XSTIFF_STIFFNESS_C_H_ */
