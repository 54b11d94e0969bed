# Rendering (src/render): offline PNG images through OSMesa and libpng.
# Outside the core: its own archive, linked by the programs that draw.
#
# Other fragments link it with   $$(RENDER_LIB) $$(LIB) $$(RENDER_LIBS)
# (secondary expansion, since mk/*.mk are read in name order).
DEBIAN_PACKAGES += libosmesa6-dev libpng-dev

RENDER_SRC    = $(wildcard src/render/*.c)
RENDER_OBJ    = $(patsubst %.c,$(BUILD)/%.o,$(RENDER_SRC))
RENDER_LIB    = $(BUILD)/libimoabc-render.a
RENDER_CFLAGS := $(shell pkg-config --cflags osmesa libpng 2>/dev/null)
# OSMesa is not linked: src/render/gl.c loads it at the first canvas, so a
# program that draws nothing starts without Mesa and LLVM (render/gl.h).
RENDER_LIBS   := $(shell pkg-config --libs libpng 2>/dev/null || echo -lpng16) -ldl -lm
CFLAGS_src_render_ = $(RENDER_CFLAGS)

$(RENDER_LIB): $(RENDER_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

lib: $(RENDER_LIB)

# The test also writes an LCM log and runs imoabc-render on it.
TEST_OBJS_test_render = $(RENDER_LIB) $(LCM_LIB)
TEST_LIBS_test_render = $(RENDER_LIBS) $(LCM_LIBS)
$(BUILD)/tests/test_render.o: CPPFLAGS += $(LCM_CPPFLAGS)
$(BUILD)/tests/test_render.o: | $(LCM_GEN_STAMP)
$(BUILD)/tests/test_render: | $(BUILD)/bin/imoabc-render

# LeakSanitizer: OSMesa keeps 640 bytes from its first MakeCurrent until
# exit; that one library is suppressed, everything else is still checked.
ifeq ($(SAN),1)
export LSAN_OPTIONS ?= suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0
endif

# ---- imoabc-render: reads maps, CSV files and LCM logs (needs the LCM glue) ----
RENDER_APP     = $(BUILD)/bin/imoabc-render
RENDER_APP_OBJ = $(BUILD)/apps/imoabc-render.o $(BUILD)/apps/render_input.o \
                 $(BUILD)/apps/outputs.o
$(RENDER_APP_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(RENDER_APP_OBJ): | $(LCM_GEN_STAMP)
$(RENDER_APP): $(RENDER_APP_OBJ) $(CLI_OBJ) $(RENDER_LIB) $$(LCM_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(RENDER_APP_OBJ) $(CLI_OBJ) $(RENDER_LIB) $(LCM_LIB) $(LIB) $(RENDER_LIBS) \
	    $(LCM_LIBS) -lm -o $@
PROGRAMS += $(RENDER_APP)

# ---- make report: plan on every bundled map, write docs/report/ ----
# Per map: <map>-paths.png (map, IMO-ABC Pareto set, knee) from imoabc-plan
# --png, and <map>-front.png (IMO-ABC front against the exact BOA* front on
# the 8-connected grid, ideal and nadir) from imoabc-render. Fixed seed, so
# the images are reproducible; the CSVs stay in $(BUILD)/report.
REPORT_MAPS  = $(sort $(wildcard maps/*.map))
REPORT_DIR   = docs/report
REPORT_WORK  = $(BUILD)/report
REPORT_SEED ?= 1
REPORT_PLAN  = $(BUILD)/bin/imoabc-plan
.PHONY: report
report: $(REPORT_PLAN) $(RENDER_APP)
	@mkdir -p $(REPORT_DIR) $(REPORT_WORK)
	@test -n "$(REPORT_MAPS)" || { echo "report: no maps/*.map"; exit 1; }
	@set -e; for m in $(REPORT_MAPS); do \
	    n=$$(basename $$m .map); \
	    echo "report: $$n"; \
	    $(REPORT_PLAN) --map $$m --seed $(REPORT_SEED) --quiet \
	        --png $(REPORT_DIR)/$$n-paths.png \
	        --front-csv $(REPORT_WORK)/$$n-imoabc-front.csv \
	        --paths-csv $(REPORT_WORK)/$$n-imoabc-paths.csv; \
	    $(REPORT_PLAN) --map $$m --algo boa --quiet \
	        --front-csv $(REPORT_WORK)/$$n-boa-front.csv; \
	    $(RENDER_APP) --map $$m \
	        --front-csv IMO-ABC=$(REPORT_WORK)/$$n-imoabc-front.csv \
	        --front-csv "BOA* (8-connected grid)=$(REPORT_WORK)/$$n-boa-front.csv" \
	        --front-png $(REPORT_DIR)/$$n-front.png; \
	done
	@echo "report: images in $(REPORT_DIR)/"
