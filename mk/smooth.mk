# ---- make bench-smooth: $(BENCH_DIR)/smooth.md (docs/smoothing.md) ----
# What smoothing a Pareto set costs next to planning it, on the bundled maps.
BENCH_SMOOTH     = $(BUILD)/bin/bench-smooth
BENCH_SMOOTH_OBJ = $(BUILD)/tools/bench-smooth.o
$(BENCH_SMOOTH): $(BENCH_SMOOTH_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -lm -o $@
BENCH_TARGETS += bench-smooth
SMOOTH_RUNS ?= 30
.PHONY: bench-smooth
bench-smooth: $(BENCH_SMOOTH)
	@mkdir -p $(BENCH_DIR)
	$(BENCH_SMOOTH) --runs $(SMOOTH_RUNS) --out $(BENCH_DIR)/smooth.md $(sort $(wildcard maps/*.map))
