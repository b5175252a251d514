# The golden-vector program the Make and pkg-config consumers build against
# the core, and its run: the host golden test (tests/c/test_golden.c around
# tests/golden/golden_run.c) with the cases embedded by
# tests/golden/gen_c_header.py.  The including Makefile sets:
#   BUILD            output directory
#   RUNNER_CPPFLAGS  include path and defines of the core
#   RUNNER_LIBS      the core (objects or -laoa3d) and its libraries
#   RUNNER_DEPS      prerequisites of the link (the core's objects)
# Optional: EXPECTED_MAX_UAVS (the AOA_MAX_UAVS the runner must see),
# GOLDEN_DIR, PYTHON.  The cases embedded are those with m <= the
# -DAOA_MAX_UAVS=N of RUNNER_CPPFLAGS (256, the header's default, without).
AOA3D_CONSUMERS_DIR := $(dir $(lastword $(MAKEFILE_LIST)))
AOA3D_GOLDEN_SRC := $(AOA3D_CONSUMERS_DIR)../golden
GOLDEN_DIR ?= $(AOA3D_GOLDEN_SRC)
PYTHON ?= python3
GOLDEN_MAX_M := $(or $(patsubst -DAOA_MAX_UAVS=%,%,$(filter -DAOA_MAX_UAVS=%,$(RUNNER_CPPFLAGS))),256)
# the runner's compile and link flags (default: the project's CFLAGS)
RUNNER_CFLAGS ?= $(CFLAGS)
RUNNER_SRCS := $(AOA3D_CONSUMERS_DIR)../c/test_golden.c $(AOA3D_CONSUMERS_DIR)max_uavs_check.c
ifneq ($(EXPECTED_MAX_UAVS),)
RUNNER_CPPFLAGS += -DAOA3D_EXPECTED_MAX_UAVS=$(EXPECTED_MAX_UAVS)
endif

$(BUILD)/golden/golden_data.h: $(wildcard $(GOLDEN_DIR)/*.txt) $(AOA3D_GOLDEN_SRC)/gen_c_header.py
	@mkdir -p $(@D)
	$(PYTHON) $(AOA3D_GOLDEN_SRC)/gen_c_header.py --max-m $(GOLDEN_MAX_M) --dir $(GOLDEN_DIR) -o $@

$(BUILD)/golden_runner: $(RUNNER_SRCS) $(RUNNER_DEPS) $(BUILD)/golden/golden_data.h
	@mkdir -p $(@D)
	$(CC) $(RUNNER_CFLAGS) $(RUNNER_CPPFLAGS) -I$(BUILD)/golden -I$(AOA3D_GOLDEN_SRC) -o $@ $(RUNNER_SRCS) $(RUNNER_LIBS)

check: $(BUILD)/golden_runner
	$(BUILD)/golden_runner

.PHONY: check
