/* Names of the status codes, for logs and for the Python exceptions. */
#include "aoa3d.h"

const char *aoa_status_name(int status)
{
    switch (status) {
    case AOA_OK: return "AOA_OK";
    case AOA_ERR_NULL: return "AOA_ERR_NULL";
    case AOA_ERR_TOO_FEW: return "AOA_ERR_TOO_FEW";
    case AOA_ERR_TOO_MANY: return "AOA_ERR_TOO_MANY";
    case AOA_ERR_NONFINITE: return "AOA_ERR_NONFINITE";
    case AOA_ERR_RANGE: return "AOA_ERR_RANGE";
    case AOA_ERR_ILL_CONDITIONED: return "AOA_ERR_ILL_CONDITIONED";
    case AOA_ERR_ITERATIONS: return "AOA_ERR_ITERATIONS";
    case AOA_ERR_OVERFLOW: return "AOA_ERR_OVERFLOW";
    case AOA_ERR_DEGENERATE: return "AOA_ERR_DEGENERATE";
    case AOA_ERR_SIGMA: return "AOA_ERR_SIGMA";
    default: return "AOA_ERR_UNKNOWN";
    }
}
