# ---- make bench-track: $(BENCH_DIR)/tracking.md (docs/smoothing.md) ----
# The LCM demo on every bundled map (and the ROS map smoothers_world when
# ../shared/maps has it), polylines against smoothed curves, measured from
# the demo's log by track-report.
TRACK_REPORT     = $(BUILD)/bin/track-report
TRACK_REPORT_OBJ = $(BUILD)/tools/track-report.o
$(TRACK_REPORT_OBJ): CPPFLAGS += $(LCM_CPPFLAGS) $(RENDER_CFLAGS)
$(TRACK_REPORT_OBJ): | $(LCM_GEN_STAMP)
$(TRACK_REPORT): $(TRACK_REPORT_OBJ) $(RENDER_LIB) $$(LCM_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(TRACK_REPORT_OBJ) $(RENDER_LIB) $(LCM_LIB) $(LIB) $(RENDER_LIBS) \
	    $(LCM_LIBS) -lm -o $@
PROGRAMS += $(TRACK_REPORT)

TRACK_RUNS ?= 3
.PHONY: bench-track
bench-track: $(TRACK_REPORT) $(SIM) $(GOAL) $(PLANNERD)
	@mkdir -p $(BENCH_DIR)
	IMOABC_BIN=$(CURDIR)/$(BUILD)/bin TRACK_RUNS=$(TRACK_RUNS) \
	    tools/bench-tracking.sh --out $(BENCH_DIR)/tracking.md --plots $(BENCH_DIR) \
	    --work $(BUILD)/bench-track
BENCH_TARGETS += bench-track
