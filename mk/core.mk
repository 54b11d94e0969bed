# Core library (src/core and its rooms: libm only), the planner driver
# (src/run: the caller's clock and callback, nothing else), map I/O
# (src/mapio: libc only) and the error detail every module outside the core
# fills (src/util: imoabc/error.h, libc only). cortex-m4 builds src/core alone. rwildcard: every file below a folder that matches a pattern.
rwildcard = $(foreach d,$(wildcard $(1:=/*)),$(call rwildcard,$d,$2) $(filter $(subst *,%,$2),$d))
CORE_SRC  = $(sort $(call rwildcard,src/core,*.c))
RUN_SRC   = $(wildcard src/run/*.c)
MAPIO_SRC = $(wildcard src/mapio/*.c)
UTIL_SRC  = $(wildcard src/util/*.c)
LIB_OBJ   = $(patsubst %.c,$(BUILD)/%.o,$(CORE_SRC) $(RUN_SRC) $(MAPIO_SRC) $(UTIL_SRC))

$(LIB): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

# Unit tests: tests/test_<module>.c, one CMocka binary per module. A module's
# extra objects and libraries go in TEST_OBJS_<name> / TEST_LIBS_<name>.
CORE_TEST_SRC = $(wildcard tests/test_*.c)
TESTS += $(patsubst tests/%.c,$(BUILD)/tests/%,$(CORE_TEST_SRC))

$(BUILD)/tests/%: $(BUILD)/tests/%.o $$(TEST_OBJS_$$*) $(LIB) $(BUILD)/tests/support/checker.o
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(TEST_LDFLAGS_$*) $< $(TEST_OBJS_$*) $(BUILD)/tests/support/checker.o \
	    $(LIB) $(TEST_LIBS_$*) -lcmocka -lm -o $@

# Arm Cortex-M4 freestanding build of the core, to prove it needs no OS.
ARM_CC    = arm-none-eabi-gcc
ARM_FLAGS = -std=c99 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 \
            -ffreestanding -Os -Wall -Wextra -Wpedantic -Werror -Iinclude -Isrc \
            -DIMOABC_MAX_GRID_DIM=256 -DIMOABC_MAX_CELLS=65536L
.PHONY: cortex-m4
cortex-m4:
	@mkdir -p build-arm
	@rm -f build-arm/*.o build-arm/libimoabc-m4.a
	@for f in $(CORE_SRC); do \
	    echo "$(ARM_CC) $$f"; \
	    o=$$(echo $${f#src/} | tr / _); \
	    $(ARM_CC) $(ARM_FLAGS) -c $$f -o build-arm/$${o%.c}.o || exit 1; \
	done
	arm-none-eabi-ar rcs build-arm/libimoabc-m4.a build-arm/*.o
	@echo "core builds freestanding for Cortex-M4: build-arm/libimoabc-m4.a"
DEBIAN_PACKAGES += gcc-arm-none-eabi libnewlib-arm-none-eabi

# The planner test counts heap calls during step through link-time wrappers.
TEST_LDFLAGS_test_planner = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free
# The smoother's test counts heap calls while it smooths the planners' paths.
TEST_LDFLAGS_test_smooth = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc
# ... and the set's test while it smooths and filters the planners' fronts.
TEST_LDFLAGS_test_smooth_set = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc
