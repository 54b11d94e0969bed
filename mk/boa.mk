# BOA*, the exact bi-objective reference (src/core/planners/boa.c is picked up by
# mk/core.mk), and boa-calibrate, the tool that compares the bundled maps
# with the paper's numbers (docs/maps.md).

# The test counts heap allocations around the search.
TEST_LDFLAGS_test_boa = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc
# The any-angle reference (src/core/planners/anyangle.c), as BOA* a
# reference, allocates nothing either.
TEST_LDFLAGS_test_anyangle = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc

BOA_CALIBRATE = $(BUILD)/tools/boa-calibrate
$(BOA_CALIBRATE): $(BUILD)/tools/boa-calibrate.o $(CLI_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -lm -o $@
PROGRAMS += $(BOA_CALIBRATE)

# Calibration report of the four bundled maps against the paper's knees
# (Table 9); IMOABC_RUNS seeds of IMO-ABC each.
IMOABC_RUNS ?= 10
.PHONY: calibrate-maps
calibrate-maps: $(BOA_CALIBRATE)
	$(BOA_CALIBRATE) --imoabc $(IMOABC_RUNS) \
	    --knee 484.78,13.35 --knee 568.34,26.88 --knee 659.28,5.23 --knee 510.27,5.34 \
	    maps/map1.map maps/map2.map maps/map3.map maps/map4.map
