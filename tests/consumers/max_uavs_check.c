/*
 * Compiled into every consumer's golden runner: fails the build unless the
 * AOA_MAX_UAVS that reached this file through the consumer's integration
 * path (CMake target, installed package, Make fragment, pkg-config file)
 * is the one the core was configured with.  A user compiled with another
 * value than the library would misread every aoa_state_*.
 */
#include "aoa3d.h"

#ifdef AOA3D_EXPECTED_MAX_UAVS
#if AOA_MAX_UAVS != AOA3D_EXPECTED_MAX_UAVS
#error "AOA_MAX_UAVS seen by the user differs from the configured capacity"
#endif
#endif

/* ISO C forbids an empty translation unit. */
typedef int aoa3d_max_uavs_checked;
