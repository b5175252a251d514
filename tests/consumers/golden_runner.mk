# The golden-vector program the Make and pkg-config consumers build against
# the core, and its run.  The including Makefile sets:
#   BUILD            output directory
#   RUNNER_CPPFLAGS  include path and defines of the core
#   RUNNER_LIBS      the core (objects or -laoa3d) and its libraries
#   RUNNER_DEPS      prerequisites of the link (the core's objects)
# Optional: EXPECTED_MAX_UAVS (the AOA_MAX_UAVS the runner must see),
# GOLDEN_RUNNER (source), GOLDEN_DIR.
AOA3D_CONSUMERS_DIR := $(dir $(lastword $(MAKEFILE_LIST)))
GOLDEN_RUNNER ?= $(AOA3D_CONSUMERS_DIR)../c/test_golden.c
GOLDEN_DIR ?= $(AOA3D_CONSUMERS_DIR)../golden
RUNNER_SRCS := $(GOLDEN_RUNNER) $(AOA3D_CONSUMERS_DIR)max_uavs_check.c
ifneq ($(EXPECTED_MAX_UAVS),)
RUNNER_CPPFLAGS += -DAOA3D_EXPECTED_MAX_UAVS=$(EXPECTED_MAX_UAVS)
endif

$(BUILD)/golden_runner: $(RUNNER_SRCS) $(RUNNER_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(RUNNER_CPPFLAGS) -o $@ $(RUNNER_SRCS) $(RUNNER_LIBS)

check: $(BUILD)/golden_runner
	$(BUILD)/golden_runner $(GOLDEN_DIR)

.PHONY: check
