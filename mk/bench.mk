# imoabc-bench: the paper's experiments (docs/experiments.md), and the
# statistics and table writers it uses (src/bench, tested by
# tests/test_bench.c).
#
#   make experiments                every study, tables into docs/experiments/
#   make experiments-ablation       one study (also -compare, -convergence,
#                                   -taguchi, -nadir, -improve, -anytime)
#   make experiments-generated      the improve study on generated maps (rooms,
#                                   long routes, shelves; tools/gen-maps.py)
#   EXP_RUNS=30 EXP_JOBS=2          runs per algorithm and map, worker processes
BENCH_SRC     = $(wildcard src/bench/*.c)
BENCH_OBJ     = $(patsubst %.c,$(BUILD)/%.o,$(BENCH_SRC))
BENCH_APP     = $(BUILD)/bin/imoabc-bench
# The program: apps/bench/main.c and one file per study (apps/bench/*.c).
BENCH_APP_SRC = $(wildcard apps/bench/*.c)
BENCH_APP_OBJ = $(patsubst %.c,$(BUILD)/%.o,$(BENCH_APP_SRC))

$(BENCH_APP): $(BENCH_APP_OBJ) $(BENCH_OBJ) $(CLI_OBJ) $$(RENDER_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(BENCH_APP_OBJ) $(BENCH_OBJ) $(CLI_OBJ) $(RENDER_LIB) $(LIB) $(RENDER_LIBS) \
	    -lm -o $@
PROGRAMS += $(BENCH_APP)

TEST_OBJS_test_bench = $(BENCH_OBJ)
TEST_OBJS_test_homotopy = $(BENCH_OBJ)

EXP_RUNS ?= 30
EXP_JOBS ?= 2
EXP_OUT  ?= docs/experiments
EXP_STUDIES = ablation compare convergence taguchi nadir improve anytime
.PHONY: experiments $(addprefix experiments-,$(EXP_STUDIES))
experiments: $(BENCH_APP)
	$(BENCH_APP) all --runs $(EXP_RUNS) --jobs $(EXP_JOBS) --out $(EXP_OUT)
$(addprefix experiments-,$(EXP_STUDIES)): experiments-%: $(BENCH_APP)
	$(BENCH_APP) $* --runs $(EXP_RUNS) --jobs $(EXP_JOBS) --out $(EXP_OUT)

# Generated maps (tools/gen-maps.py writes them with a nadir from BOA*'s
# front). The serpentine corridors are generated but left out of the study:
# no sampling planner finds a path through them (docs/improved.md).
GEN_MAPS_DIR = $(BUILD)/genmaps
GEN_STUDY_MAPS = rooms-1 rooms-2 long-1 long-2 shelves-1 shelves-2
.PHONY: experiments-generated
experiments-generated: $(BENCH_APP) $(BUILD)/bin/imoabc-plan
	python3 tools/gen-maps.py $(GEN_MAPS_DIR) $(BUILD)/bin/imoabc-plan
	@mkdir -p $(EXP_OUT)/generated
	$(BENCH_APP) improve --runs $(EXP_RUNS) --jobs $(EXP_JOBS) --out $(EXP_OUT)/generated \
	    $(addprefix $(GEN_MAPS_DIR)/,$(addsuffix .map,$(GEN_STUDY_MAPS)))

# The test also runs the program (exit codes, one worker against two).
$(BUILD)/tests/test_bench.o: CPPFLAGS += -DIMOABC_BENCH_BIN='"$(BENCH_APP)"' \
    -DIMOABC_TEST_WORK='"$(BUILD)/tests"'
$(BUILD)/tests/test_bench: | $(BENCH_APP)
