/* The C API from a C compiler: <xstiff/stiffness_c.h> is plain C. */
#include <xstiff/stiffness_c.h>

const char* VersionSeenFromC(void) { return xstiff_version(); }
