# Consumer: a plain Makefile that compiles the core from aoa3d.mk's
# variables, as a vendor or IDE-generated firmware Makefile would, and runs
# the golden vectors.
#
#   make -C tests/consumers/make BUILD=/tmp/aoa3d-make check
HERE := $(dir $(lastword $(MAKEFILE_LIST)))
BUILD ?= build
CFLAGS ?= -O2
AOA3D_MAX_UAVS ?= 64
EXPECTED_MAX_UAVS ?= $(AOA3D_MAX_UAVS)

include $(HERE)../../../aoa3d.mk

# One object per core source, under $(BUILD); the core's required flags
# come after the project's own.
AOA3D_OBJS := $(patsubst $(AOA3D_DIR)%.c,$(BUILD)/%.o,$(AOA3D_SRCS))

$(BUILD)/%.o: $(AOA3D_DIR)%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(AOA3D_CFLAGS) $(AOA3D_DEFINES) $(AOA3D_INCLUDES) -c $< -o $@

RUNNER_CPPFLAGS := $(AOA3D_DEFINES) $(AOA3D_INCLUDES)
RUNNER_DEPS := $(AOA3D_OBJS)
RUNNER_LIBS := $(AOA3D_OBJS) $(AOA3D_LDLIBS)
include $(HERE)../golden_runner.mk
