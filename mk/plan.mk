# imoabc-plan: the command-line planner (map I/O, core, BOA*, renderer).
PLAN     = $(BUILD)/bin/imoabc-plan
PLAN_OBJ = $(BUILD)/apps/imoabc-plan.o $(BUILD)/apps/plan_report.o $(BUILD)/apps/plan_curves.o \
           $(BUILD)/apps/outputs.o
$(PLAN): $(PLAN_OBJ) $(CLI_OBJ) $$(RENDER_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(PLAN_OBJ) $(CLI_OBJ) $(RENDER_LIB) $(LIB) $(RENDER_LIBS) -lm -o $@
PROGRAMS += $(PLAN)

# ---- make bench-core: $(BENCH_DIR)/core.md ----
BENCH_CORE     = $(BUILD)/bin/bench-core
BENCH_CORE_OBJ = $(BUILD)/tools/bench-core.o
$(BENCH_CORE): $(BENCH_CORE_OBJ) $(CLI_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -lm -o $@
BENCH_TARGETS += bench-core
.PHONY: bench-core
bench-core: $(BENCH_CORE)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_CORE) --out $(BENCH_DIR)/core.md --work $(BUILD) $(sort $(wildcard maps/*.map))

# tests/test_plan_cli.c runs the program as a user would.
$(BUILD)/tests/test_plan_cli.o: CPPFLAGS += -DIMOABC_PLAN_BIN='"$(PLAN)"' \
    -DIMOABC_TEST_WORK='"$(BUILD)/tests"'
$(BUILD)/tests/test_plan_cli: | $(PLAN)

# tests/test_plan_curves.c runs it with --min-turn-radius and checks the curves.
$(BUILD)/tests/test_plan_curves.o: CPPFLAGS += -DIMOABC_PLAN_BIN='"$(PLAN)"' \
    -DIMOABC_TEST_WORK='"$(BUILD)/tests"'
$(BUILD)/tests/test_plan_curves: | $(PLAN)

# tests/test_plan_inflation.c runs it with --inflation-radius.
$(BUILD)/tests/test_plan_inflation.o: CPPFLAGS += -DIMOABC_PLAN_BIN='"$(PLAN)"' \
    -DIMOABC_TEST_WORK='"$(BUILD)/tests"'
$(BUILD)/tests/test_plan_inflation: | $(PLAN)

# ---- make bench-inflation: $(BENCH_DIR)/inflation.md (docs/model.md) ----
INFLATION_MAP ?= ../shared/maps/ros/smoothers_world.yaml
BENCH_TARGETS += bench-inflation
.PHONY: bench-inflation
bench-inflation: $(PLAN)
	@mkdir -p $(BENCH_DIR)
	sh tools/bench-inflation.sh $(PLAN) $(INFLATION_MAP) $(BENCH_DIR)/inflation.md 10

# ---- make bench-scale: $(BENCH_DIR)/scale.md (time and memory against map size) ----
BENCH_SCALE     = $(BUILD)/bin/bench-scale
BENCH_SCALE_OBJ = $(BUILD)/tools/bench-scale.o
SCALE_RUNS ?= 5
$(BENCH_SCALE): $(BENCH_SCALE_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -lm -o $@
PROGRAMS += $(BENCH_SCALE)
BENCH_TARGETS += bench-scale
.PHONY: bench-scale
bench-scale: $(BENCH_SCALE)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_SCALE) --out $(BENCH_DIR)/scale.md --work $(BUILD) --runs $(SCALE_RUNS)

# ---- make experiments-pairs: docs/experiments/pairs*.md (issue 19's real maps) ----
# The default IMO-ABC against NSGA-II, BOA*'s grid front and the any-angle
# optimum on many random long start/goal pairs of the bundled ROS map,
# generated indoor maps (tools/gen-maps.py), generated MovingAI maze and
# cave maps (tools/gen-movingai.py) and the paper's four; pairs.md the
# default (its grid seeds on), pairs-unseeded.md the default without them
# (--grid-seeds 0).
BENCH_PAIRS     = $(BUILD)/bin/bench-pairs
BENCH_PAIRS_OBJ = $(BUILD)/tools/bench-pairs.o $(BUILD)/src/bench/homotopy.o
PAIRS_N     ?= 30
PAIRS_RUNS  ?= 3
PAIRS_OUT   ?= docs/experiments
PAIRS_ROS   ?= ../shared/maps/ros/smoothers_world.yaml
PAIRS_MAPS   = $(PAIRS_ROS) $(addprefix $(BUILD)/genmaps/,rooms-1.map long-1.map shelves-1.map \
               maze-1.map cave-1.map) $(wildcard maps/map*.map)
$(BENCH_PAIRS): $(BENCH_PAIRS_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -lm -o $@
PROGRAMS += $(BENCH_PAIRS)
$(BUILD)/tests/test_bench_pairs.o: CPPFLAGS += -DIMOABC_PAIRS_BIN='"$(BENCH_PAIRS)"' \
    -DIMOABC_TEST_WORK='"$(BUILD)/tests"'
$(BUILD)/tests/test_bench_pairs: | $(BENCH_PAIRS)
.PHONY: experiments-pairs
experiments-pairs: $(BENCH_PAIRS) $(PLAN)
	python3 tools/gen-maps.py $(BUILD)/genmaps $(PLAN)
	python3 tools/gen-movingai.py $(BUILD)/genmaps 1
	@mkdir -p $(PAIRS_OUT)
	$(BENCH_PAIRS) --out $(PAIRS_OUT)/pairs.md --pairs $(PAIRS_N) --runs $(PAIRS_RUNS) \
	    $(PAIRS_MAPS)
	$(BENCH_PAIRS) --out $(PAIRS_OUT)/pairs-unseeded.md --pairs $(PAIRS_N) --runs $(PAIRS_RUNS) \
	    --grid-seeds 0 $(PAIRS_MAPS)
