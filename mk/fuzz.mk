# Hardening (docs/reliability.md): fuzz targets, their corpus replays, the
# bad-input catalogue, static analysis and the core-rules check.
#
#   make fuzz           build the libFuzzer targets (clang, ASan + UBSan) into
#                       build-fuzz/ and run each for FUZZ_TIME seconds on its
#                       corpus (fuzz/corpus/<name>, checked in; new inputs go to
#                       build-fuzz/corpus/<name>); summary in build-fuzz/fuzz-summary.md
#   make fuzz-replay    replay every checked-in corpus with the ordinary build
#                       (also part of make test: $(BUILD)/fuzz/replay_<name>)
#   make lint           cppcheck and clang-tidy (.clang-tidy) on our sources
#   make core-rules     the core has no recursion, unbounded loop or allocation
DEBIAN_PACKAGES += clang libclang-rt-14-dev cppcheck clang-tidy valgrind python3

FUZZ_NAMES  = $(patsubst fuzz/fuzz_%.c,%,$(wildcard fuzz/fuzz_*.c))
FUZZ_COMMON = $(BUILD)/fuzz/common.o
FUZZ_TIME  ?= 60
FUZZ_BUILD  = build-fuzz

# Per target: the objects and libraries besides fuzz/common.o and the core.
FUZZ_DEPS_native   = $(BUILD)/fuzz/mapcheck.o
FUZZ_DEPS_movingai = $(BUILD)/fuzz/mapcheck.o
FUZZ_DEPS_ros      = $(BUILD)/fuzz/mapcheck.o
FUZZ_DEPS_core     = $(BUILD)/tests/support/checker.o
FUZZ_DEPS_csv      = $(RENDER_LIB)
FUZZ_LIBS_csv      = $(RENDER_LIBS)
FUZZ_DEPS_lcm_msgs = $(LCM_LIB)
FUZZ_LIBS_lcm_msgs = $(LCM_LIBS)
FUZZ_DEPS_plannerd = $(LCM_LIB) $(BUILD)/tests/support/checker.o
FUZZ_LIBS_plannerd = $(LCM_LIBS)
FUZZ_DEPS_lcm_log  = $(LCM_LIB)
FUZZ_LIBS_lcm_log  = $(LCM_LIBS)

FUZZ_LCM_OBJ = $(BUILD)/fuzz/fuzz_lcm_msgs.o $(BUILD)/fuzz/fuzz_plannerd.o
$(FUZZ_LCM_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(FUZZ_LCM_OBJ): | $$(LCM_GEN_STAMP)

# ---- corpus replays: ordinary binaries, run by make test ----
FUZZ_REPLAYS = $(patsubst %,$(BUILD)/fuzz/replay_%,$(FUZZ_NAMES))
TESTS += $(FUZZ_REPLAYS)

$(BUILD)/fuzz/replay_%.o: fuzz/replay.c fuzz/fuzz.h
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -DFUZZ_CORPUS='"fuzz/corpus/$*"' -DFUZZ_WORK='"$(BUILD)/fuzz"' \
	    -c $< -o $@

$(BUILD)/fuzz/replay_%: $(BUILD)/fuzz/replay_%.o $(BUILD)/fuzz/fuzz_%.o $(FUZZ_COMMON) \
                        $$(FUZZ_DEPS_$$*) $(LIB)
	$(CC) $(LDFLAGS) $(filter %.o,$^) $(filter %.a,$^) $(LIB) $(FUZZ_LIBS_$*) -lm -o $@

.PHONY: fuzz-replay
fuzz-replay: $(FUZZ_REPLAYS)
	@for t in $(FUZZ_REPLAYS); do echo "== $$t"; $$t || exit 1; done

# ---- libFuzzer binaries: only in the clang sub-make of make fuzz ----
ifeq ($(FUZZ),1)
FUZZ_BINS = $(patsubst %,$(BUILD)/fuzz/fuzz_%,$(FUZZ_NAMES))
$(BUILD)/fuzz/fuzz_%: $(BUILD)/fuzz/fuzz_%.o $(FUZZ_COMMON) $$(FUZZ_DEPS_$$*) $(LIB)
	$(CC) $(LDFLAGS) -fsanitize=fuzzer $(filter %.o,$^) $(filter %.a,$^) $(LIB) \
	    $(FUZZ_LIBS_$*) -lm -o $@
.PHONY: fuzz-bins
fuzz-bins: $(FUZZ_BINS)
endif

.PHONY: fuzz fuzz-build
fuzz-build:
	$(MAKE) FUZZ=1 SAN=1 CC=clang BUILD=$(FUZZ_BUILD) \
	    EXTRA_CFLAGS=-fsanitize=fuzzer-no-link fuzz-bins
fuzz: fuzz-build
	fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_TIME) $(FUZZ_NAMES)

# ---- static analysis ----
LINT_SRC = $(sort $(wildcard src/*/*.c) $(wildcard src/*/*/*.c) $(wildcard apps/*.c) \
             $(wildcard apps/bench/*.c) $(wildcard tools/*.c) \
             $(wildcard fuzz/*.c) $(wildcard tests/support/*.c) tests/test_badinput.c \
             $(wildcard tests/lcm/load_*.c) tests/lcm/faults.c)
.PHONY: lint cppcheck clang-tidy core-rules
cppcheck: $$(LCM_GEN_STAMP)
	cppcheck --quiet --error-exitcode=1 --std=c99 --enable=warning,performance,portability \
	    --inline-suppr --suppress=missingIncludeSystem --suppressions-list=tools/cppcheck.supp \
	    -D__GNUC__ -DCCD_DOUBLE \
	    -Iinclude -Isrc -Itests -I$(LCM_GEN_DIR) $(LINT_SRC)
LINT_JOBS ?= 2
clang-tidy: $$(LCM_GEN_STAMP)
	tools/run-clang-tidy.sh $(LINT_JOBS) $(LINT_SRC) -- \
	    $(CPPFLAGS) -Itests $(LCM_CPPFLAGS) $(RENDER_CFLAGS) $(CCD_CFLAGS) -std=c99
lint: cppcheck clang-tidy core-rules
core-rules:
	tools/check-core-rules.sh

# ---- seeds: the LCM corpora start from valid encodings (fuzz/seeds.c) ----
FUZZ_SEEDS = $(BUILD)/fuzz/seeds
$(BUILD)/fuzz/seeds.o: CPPFLAGS += $(LCM_CPPFLAGS)
$(BUILD)/fuzz/seeds.o: | $$(LCM_GEN_STAMP)
$(FUZZ_SEEDS): $(BUILD)/fuzz/seeds.o $(BUILD)/tests/lcm/lcmtest.o $$(LCM_LIB) $(LIB)
	$(CC) $(LDFLAGS) $^ $(LCM_LIBS) -lm -o $@
.PHONY: fuzz-seeds
fuzz-seeds: $(FUZZ_SEEDS)
	@mkdir -p fuzz/corpus/lcm_msgs fuzz/corpus/plannerd
	$(FUZZ_SEEDS) fuzz/corpus/lcm_msgs fuzz/corpus/plannerd
.PRECIOUS: $(BUILD)/fuzz/%.o

# ---- the bad-input catalogue links the LCM glue and the CSV readers ----
$(BUILD)/tests/test_badinput.o: CPPFLAGS += $(LCM_CPPFLAGS)
$(BUILD)/tests/test_badinput.o: | $$(LCM_GEN_STAMP)
TEST_OBJS_test_badinput = $(BUILD)/tests/lcm/lcmtest.o $(LCM_LIB) $(RENDER_LIB)
TEST_LIBS_test_badinput = $(LCM_LIBS) $(RENDER_LIBS)

# ---- the daemon under load and faults (tests/lcm/load_plannerd.c) ----
LOAD_TEST     = $(BUILD)/tests/lcm/load_plannerd
LOAD_TEST_OBJ = $(BUILD)/tests/lcm/load_plannerd.o
LOAD_SECONDS ?= 10
LOAD_RATE    ?= 1000
$(LOAD_TEST_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(LOAD_TEST_OBJ): | $$(LCM_GEN_STAMP)
$(LOAD_TEST): $(LOAD_TEST_OBJ) $(BUILD)/tests/lcm/lcmtest.o $(BUILD)/tests/support/checker.o \
              $$(LCM_LIB) $(LIB)
	$(CC) $(LDFLAGS) $^ $(LCM_LIBS) -lm -o $@
PROGRAMS += $(LOAD_TEST)
.PHONY: load-test
load-test: $(LOAD_TEST) $$(PLANNERD)
	$(LOAD_TEST) --plannerd $(PLANNERD) --seconds $(LOAD_SECONDS) --rate $(LOAD_RATE) \
	    --out $(BUILD)/load-plannerd.md
	@cat $(BUILD)/load-plannerd.md

# ---- deadlines: how late a request with a deadline returns, per map ----
DEADLINE_BENCH     = $(BUILD)/tests/lcm/load_deadline
DEADLINE_BENCH_OBJ = $(BUILD)/tests/lcm/load_deadline.o
DEADLINE_RUNS     ?= 30
$(DEADLINE_BENCH_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(DEADLINE_BENCH_OBJ): | $$(LCM_GEN_STAMP)
$(DEADLINE_BENCH): $(DEADLINE_BENCH_OBJ) $(BUILD)/tests/lcm/lcmtest.o $$(LCM_LIB) $(LIB)
	$(CC) $(LDFLAGS) $^ $(LCM_LIBS) -lm -o $@
PROGRAMS += $(DEADLINE_BENCH)
BENCH_TARGETS += bench-deadline
.PHONY: bench-deadline
bench-deadline: $(DEADLINE_BENCH)
	$(DEADLINE_BENCH) --runs $(DEADLINE_RUNS) --out $(BUILD)/deadline.md $(sort $(wildcard maps/*.map)) \
	    || echo "bench-deadline: some request overran deadline + 1 ms (see the table)"
	@mkdir -p $(BENCH_DIR)
	@{ echo "## Deadlines (make bench-deadline)"; echo; \
	   echo "Plan requests with a deadline and an iteration budget far beyond it, handed to the"; \
	   echo "daemon's engine in-process; overrun = time to the published answer - deadline"; \
	   echo "(negative: early). The daemon stops before a step that would end past the"; \
	   echo "deadline. $(DEADLINE_RUNS) runs per map and deadline; docs/reliability.md explains."; \
	   echo; cat $(BUILD)/deadline.md; } > $(BENCH_DIR)/deadline.md
	@cat $(BUILD)/deadline.md

# The test binaries, one a line (tools/ci-hardening.sh runs them under valgrind).
.PHONY: print-tests
print-tests:
	@for t in $(TESTS); do echo $$t; done
