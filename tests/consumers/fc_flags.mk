# The "mk" route of tests/consumers/fc_flags.py: the core taken in through
# aoa3d.mk by a project Makefile, each file compiled with the project's
# flags, then aoa3d.mk's variables after them (as aoa3d.mk documents),
# then SET_TAIL (the optimisation flags that a compile rule puts last:
# Betaflight's $(CC_DEFAULT_OPTIMISATION)).
#
#   make -f tests/consumers/fc_flags.mk AOA3D_ROOT=... OUT=dir CC=... \
#        SET_CFLAGS="..." SET_TAIL="..."
include $(AOA3D_ROOT)/aoa3d.mk

OBJS := $(patsubst %.c,$(OUT)/%.o,$(notdir $(AOA3D_SRCS)))

all: $(OBJS)

$(OUT)/%.o: $(AOA3D_DIR)csrc/%.c
	@mkdir -p $(@D)
	$(CC) -c -o $@ $(SET_CFLAGS) $(AOA3D_INCLUDES) $(AOA3D_DEFINES) $(AOA3D_CFLAGS) $(SET_TAIL) $<

.PHONY: all
