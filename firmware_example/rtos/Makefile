# The FreeRTOS example (rtos_main.c) built by plain Make with aoa3d.mk, as
# a vendor's Makefile would take in the core.  CMakeLists.txt next to this
# file builds the same image with the project's CMake package.
#
#   make -C firmware_example/rtos BUILD=$PWD/build/rtos-make run
#
# BUILD: output directory (default: build/ here); OPT (default -O2),
# EXTRA_CFLAGS: compiler flags of every file; QEMU_TIMEOUT: seconds
# (default 300); PYTHON: the interpreter that writes golden_data.h.
# `run` exits with the image's status (0: every task's verdict ok).
HERE := $(dir $(lastword $(MAKEFILE_LIST)))
BUILD ?= $(HERE)build
PYTHON ?= python3
QEMU_TIMEOUT ?= 300

# The core: aoa3d.mk from the repository root (relative: no spaces).
include $(HERE)../../aoa3d.mk

FW := $(HERE)..
KERNEL := $(HERE)FreeRTOS-Kernel
GOLDEN := $(HERE)../../tests/golden

CC := arm-none-eabi-gcc
ARCH := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
OPT ?= -O2
EXTRA_CFLAGS ?=
CFLAGS := $(ARCH) $(OPT) -std=c99 -Wall -Wextra -ffunction-sections -fdata-sections \
	$(EXTRA_CFLAGS)
CPPFLAGS := $(AOA3D_DEFINES) $(AOA3D_INCLUDES) -I$(HERE) -I$(KERNEL)/include \
	-I$(KERNEL)/portable/GCC/ARM_CM4F -I$(FW) -I$(GOLDEN) -I$(BUILD)/golden
LDFLAGS := $(ARCH) -nostartfiles -T$(FW)/mps2_an386.ld -L$(FW) -Wl,--gc-sections \
	--specs=nano.specs -Wl,-Map=$(BUILD)/rtos_image.map

APP_SRCS := $(HERE)rtos_main.c $(FW)/startup.c $(FW)/semihost.c $(FW)/print.c
KERNEL_SRCS := $(KERNEL)/tasks.c $(KERNEL)/list.c $(KERNEL)/queue.c \
	$(KERNEL)/portable/GCC/ARM_CM4F/port.c

obj = $(BUILD)/$(1)/$(notdir $(2:.c=.o))
AOA3D_OBJS := $(foreach s,$(AOA3D_SRCS),$(call obj,core,$(s)))
APP_OBJS := $(foreach s,$(APP_SRCS),$(call obj,app,$(s)))
KERNEL_OBJS := $(foreach s,$(KERNEL_SRCS),$(call obj,kernel,$(s)))

all: $(BUILD)/rtos_image.elf

$(BUILD)/golden/golden_data.h: $(wildcard $(GOLDEN)/*.txt) $(GOLDEN)/gen_c_header.py
	@mkdir -p $(@D)
	$(PYTHON) $(GOLDEN)/gen_c_header.py --max-m $(AOA3D_MAX_UAVS) --dir $(GOLDEN) -o $@

# The core's files with the flags aoa3d.mk asks for, after the project's.
define compile_rule
$(call obj,$(1),$(2)): $(2) $(3)
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS) $(4) $$(CPPFLAGS) -c $$< -o $$@
endef
$(foreach s,$(AOA3D_SRCS),$(eval $(call compile_rule,core,$(s),,$(AOA3D_CFLAGS))))
# -fstack-usage: rtos_main.su gives the solver tasks' own frames, which
# rtos_stacks.py adds to the core's.
$(foreach s,$(APP_SRCS),$(eval $(call compile_rule,app,$(s),$(BUILD)/golden/golden_data.h $(wildcard $(HERE)*.h $(HERE)*.template.c),-fstack-usage)))
# The kernel as vendored, unchanged; its own warnings are not this
# example's to fix.
$(foreach s,$(KERNEL_SRCS),$(eval $(call compile_rule,kernel,$(s),$(HERE)FreeRTOSConfig.h,-w)))

$(BUILD)/rtos_image.elf: $(APP_OBJS) $(KERNEL_OBJS) $(AOA3D_OBJS)
	$(CC) $(LDFLAGS) -o $@ $^ $(AOA3D_LDLIBS)

run: $(BUILD)/rtos_image.elf
	timeout $(QEMU_TIMEOUT) qemu-system-arm -M mps2-an386 -nographic -monitor none \
		-serial none -icount shift=0,align=off,sleep=off \
		-semihosting-config enable=on,target=native -kernel $< 2>&1

.PHONY: all run
