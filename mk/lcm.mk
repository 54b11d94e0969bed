# LCM: message types (lcmtypes/), generated C and Java, the types jar, the
# message glue (src/lcm), the planner daemon and its tests.
#
# Exported for other modules:
#   LCM_GEN_DIR     directory of the generated C (add $(LCM_CPPFLAGS) to find it)
#   LCM_GEN_STAMP   order-only prerequisite for objects that include generated headers
#   LCM_GEN_OBJ     objects of the generated C (encode/decode/publish/subscribe)
#   LCM_GLUE_OBJ    objects of src/lcm (validation and conversion)
#   LCM_LIBS        link flags for liblcm
#   LCM_JAR         the jar of the Java types, for lcm-spy
DEBIAN_PACKAGES += liblcm-dev liblcm-bin liblcm-java libglib2.0-dev \
                   openjdk-17-jdk-headless openjdk-17-jre libjchart2d-java

LCM_GEN      ?= lcm-gen
LCM_JAVA_CP  ?= /usr/share/java/lcm.jar
JAVAC        ?= javac
JAR          ?= jar

LCM_TYPES     = $(sort $(wildcard lcmtypes/*.lcm))
LCM_GEN_DIR   = $(BUILD)/gen/lcm
LCM_GEN_STAMP = $(LCM_GEN_DIR)/.stamp
LCM_GEN_C     = $(patsubst lcmtypes/%.lcm,$(LCM_GEN_DIR)/imoabc_%.c,$(LCM_TYPES))
LCM_GEN_H     = $(LCM_GEN_C:.c=.h)
LCM_GEN_OBJ   = $(LCM_GEN_C:.c=.o)
LCM_CPPFLAGS  = -I$(LCM_GEN_DIR)
LCM_LIBS      = -llcm
LCM_JAR       = $(BUILD)/imoabc-types.jar

# The generated C is not warning-clean under -Wpedantic / -Wconversion.
LCM_GEN_CFLAGS = -Wno-pedantic -Wno-unused-parameter -Wno-format -Wno-conversion \
                 -Wno-missing-prototypes -Wno-strict-prototypes

$(LCM_GEN_STAMP): $(LCM_TYPES)
	@mkdir -p $(LCM_GEN_DIR)
	$(LCM_GEN) -c --c-cpath $(LCM_GEN_DIR) --c-hpath $(LCM_GEN_DIR) $(LCM_TYPES)
	@touch $@

$(LCM_GEN_C) $(LCM_GEN_H): $(LCM_GEN_STAMP) ;

$(LCM_GEN_DIR)/%.o: $(LCM_GEN_DIR)/%.c $(LCM_GEN_STAMP)
	$(CC) $(CPPFLAGS) $(LCM_CPPFLAGS) $(CFLAGS) $(LCM_GEN_CFLAGS) -c $< -o $@

# Java types and the jar lcm-spy reads.
LCM_JAVA_DIR = $(BUILD)/gen/java
$(LCM_JAR): $(LCM_TYPES)
	@rm -rf $(LCM_JAVA_DIR) && mkdir -p $(LCM_JAVA_DIR)/src $(LCM_JAVA_DIR)/classes
	$(LCM_GEN) -j --jpath $(LCM_JAVA_DIR)/src $(LCM_TYPES)
	$(JAVAC) -nowarn -cp $(LCM_JAVA_CP) -d $(LCM_JAVA_DIR)/classes $(LCM_JAVA_DIR)/src/imoabc/*.java
	$(JAR) cf $@ -C $(LCM_JAVA_DIR)/classes .

.PHONY: lcm-types
lcm-types: $(LCM_GEN_OBJ) $(LCM_JAR)
PROGRAMS += $(LCM_GEN_OBJ) $(LCM_JAR)

# ---- message glue and daemon engine (src/lcm): their own archive ----
LCM_GLUE_SRC = $(wildcard src/lcm/*.c)
LCM_GLUE_OBJ = $(patsubst %.c,$(BUILD)/%.o,$(LCM_GLUE_SRC))
LCM_LIB      = $(BUILD)/libimoabc-lcm.a

$(LCM_GLUE_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(LCM_GLUE_OBJ): | $(LCM_GEN_STAMP)

$(LCM_LIB): $(LCM_GLUE_OBJ) $(LCM_GEN_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

lib: $(LCM_LIB)

# ---- the daemon ----
PLANNERD     = $(BUILD)/bin/imoabc-plannerd
PLANNERD_OBJ = $(BUILD)/apps/imoabc-plannerd.o
$(PLANNERD_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(PLANNERD_OBJ): | $(LCM_GEN_STAMP)
$(PLANNERD): $(PLANNERD_OBJ) $(CLI_OBJ) $(LCM_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(PLANNERD_OBJ) $(CLI_OBJ) $(LCM_LIB) $(LIB) $(LCM_LIBS) -lm -o $@
PROGRAMS += $(PLANNERD)

# ---- tests: tests/test_lcm_*.c link the glue and liblcm ----
LCM_TEST_NAMES = $(patsubst tests/%.c,%,$(wildcard tests/test_lcm_*.c))
LCM_TEST_OBJS  = $(patsubst %,$(BUILD)/tests/%.o,$(LCM_TEST_NAMES)) $(BUILD)/tests/lcm/lcmtest.o
$(LCM_TEST_OBJS): CPPFLAGS += $(LCM_CPPFLAGS)
$(LCM_TEST_OBJS): | $(LCM_GEN_STAMP)
$(foreach t,$(LCM_TEST_NAMES),$(eval TEST_OBJS_$(t) = $(BUILD)/tests/lcm/lcmtest.o $(LCM_LIB)))
$(foreach t,$(LCM_TEST_NAMES),$(eval TEST_LIBS_$(t) = $(LCM_LIBS)))
# The in-process test counts heap calls inside the planning loop.
TEST_LDFLAGS_test_lcm_plannerd = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc
# Tests that start the daemon as a process need it built first.
$(BUILD)/tests/test_lcm_hub: | $(PLANNERD)
$(BUILD)/tests/test_lcm_map_server: | $$(MAP_SERVER) $$(PARAMS) $(PLANNERD)

# ---- benchmark: make bench-lcm writes $(BENCH_DIR)/lcm.md ----
LCM_BENCH     = $(BUILD)/tests/lcm/bench-lcm
LCM_BENCH_OBJ = $(BUILD)/tests/lcm/bench_lcm.o
LCM_BENCH_MAP ?= maps/map1.map
LCM_BENCH_ARGS ?=
$(LCM_BENCH_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(LCM_BENCH_OBJ): | $(LCM_GEN_STAMP)
$(LCM_BENCH): $(LCM_BENCH_OBJ) $(BUILD)/tests/lcm/lcmtest.o $(LCM_LIB) $(LIB)
	$(CC) $(LDFLAGS) $^ $(LCM_LIBS) -lm -o $@
BENCH_TARGETS += bench-lcm
.PHONY: bench-lcm
bench-lcm: $(LCM_BENCH) $(PLANNERD)
	@mkdir -p $(BENCH_DIR)
	$(LCM_BENCH) --plannerd $(PLANNERD) --map $(LCM_BENCH_MAP) --out $(BENCH_DIR)/lcm.md $(LCM_BENCH_ARGS)

# ---- lcm-spy decoding check under Xvfb (screenshots in $(BUILD)/spy-check) ----
.PHONY: spy-check
spy-check: $(PLANNERD) $(LCM_JAR) $$(SIM) $$(GOAL) $$(PARAMS)
	IMOABC_BIN=$(CURDIR)/$(BUILD)/bin IMOABC_TYPES_JAR=$(CURDIR)/$(LCM_JAR) \
	    tests/lcm/spy-check.sh $(CURDIR)/$(BUILD)/spy-check
