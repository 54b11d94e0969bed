# Robot simulation: footprint collision (src/collision, the one user of
# libccd), the kinematic simulator imoabc-sim, and the one-command LCM demo.
#
# Exported for other modules:
#   COLLISION_OBJ   objects of src/collision
#   CCD_LIBS        link flags for libccd
DEBIAN_PACKAGES += libccd-dev

CCD_CFLAGS    := $(shell pkg-config --cflags ccd 2>/dev/null)
CCD_LIBS      := $(shell pkg-config --libs ccd 2>/dev/null || echo -lccd -lm)
CFLAGS_src_collision_ = $(CCD_CFLAGS)

COLLISION_SRC = $(wildcard src/collision/*.c)
COLLISION_OBJ = $(patsubst %.c,$(BUILD)/%.o,$(COLLISION_SRC))

# Installed with collision.h, for users of the footprint check.
COLLISION_LIB = $(BUILD)/libimoabc-collision.a
$(COLLISION_LIB): $(COLLISION_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@
	ar rcs $@ $^

lib: $(COLLISION_LIB)

TEST_OBJS_test_collision = $(COLLISION_OBJ)
TEST_LIBS_test_collision = $(CCD_LIBS)

# ---- the simulator ----
SIM     = $(BUILD)/bin/imoabc-sim
SIM_OBJ = $(BUILD)/apps/imoabc-sim.o $(BUILD)/apps/map_file.o $(BUILD)/apps/moving_obstacle.o
$(SIM_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(SIM_OBJ): | $(LCM_GEN_STAMP)
$(SIM): $(SIM_OBJ) $(CLI_OBJ) $(COLLISION_OBJ) $(LCM_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(SIM_OBJ) $(CLI_OBJ) $(COLLISION_OBJ) $(LCM_LIB) $(LIB) $(LCM_LIBS) $(CCD_LIBS) -lm -o $@
PROGRAMS += $(SIM)
# tests/test_moving_obstacle.c: the simulator's scripted boxes.
TEST_OBJS_test_moving_obstacle = $(BUILD)/apps/moving_obstacle.o

# ---- the goal sender and watcher used by the demo ----
GOAL     = $(BUILD)/bin/imoabc-goal
GOAL_OBJ = $(BUILD)/apps/imoabc-goal.o $(BUILD)/apps/goal_options.o $(BUILD)/apps/goal_fit.o
$(GOAL_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(GOAL_OBJ): | $(LCM_GEN_STAMP)
$(GOAL): $(GOAL_OBJ) $(CLI_OBJ) $(COLLISION_OBJ) $(LCM_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(GOAL_OBJ) $(CLI_OBJ) $(COLLISION_OBJ) $(LCM_LIB) $(LIB) $(LCM_LIBS) $(CCD_LIBS) -lm -o $@
PROGRAMS += $(GOAL)

# ---- the one-command demo and the multi-process integration test ----
#   make lcm-demo [LCM_DEMO_ARGS="--map maps/map2.map --spy"]
#   make test-integration     every bundled map, goal reached without collision
.PHONY: lcm-demo test-integration
LCM_DEMO_ARGS ?=
# It builds what the README's next steps use as well: imoabc-render for the
# log and the types jar for lcm-spy.
lcm-demo: $(SIM) $(GOAL) $(PLANNERD) $(RENDER_APP) $(LCM_JAR)
	IMOABC_BIN=$(CURDIR)/$(BUILD)/bin apps/lcm-demo.sh $(LCM_DEMO_ARGS)

# The moving-obstacle scenario on Map1 (apps/lcm-demo.sh --dynamic): a box
# moves into the first plan's path; the robot goes around it. Runs the demo
# without the box first, for the time lost.
.PHONY: lcm-demo-dynamic
lcm-demo-dynamic: $(SIM) $(GOAL) $(PLANNERD) $(RENDER_APP) $(LCM_JAR)
	IMOABC_BIN=$(CURDIR)/$(BUILD)/bin apps/lcm-demo.sh --dynamic $(LCM_DEMO_ARGS)

# The simulator and the goal client as processes: command hygiene, the
# collision stop, malformed sets, a superseded goal.
IT_SIM     = $(BUILD)/tests/integration_sim
IT_SIM_OBJ = $(BUILD)/tests/lcm/integration_sim.o
$(IT_SIM_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(IT_SIM_OBJ): | $(LCM_GEN_STAMP)
$(IT_SIM): $(IT_SIM_OBJ) $(LCM_LIB) | $(SIM) $(GOAL) $(PLANNERD)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(IT_SIM_OBJ) $(LCM_LIB) $(LCM_LIBS) -lcmocka -lm -o $@
PROGRAMS += $(IT_SIM)

# Robot commands with the real processes: cancel, stop and resume, emergency
# stop and release mid-path (tests/lcm/integration_commands.c).
IT_CMD     = $(BUILD)/tests/integration_commands
IT_CMD_OBJ = $(BUILD)/tests/lcm/integration_commands.o
$(IT_CMD_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(IT_CMD_OBJ): | $(LCM_GEN_STAMP)
$(IT_CMD): $(IT_CMD_OBJ) $(BUILD)/tests/lcm/lcmtest.o $(LCM_LIB) $(LIB) | $(SIM) $(GOAL) $(PLANNERD)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(IT_CMD_OBJ) $(BUILD)/tests/lcm/lcmtest.o $(LCM_LIB) $(LIB) $(LCM_LIBS) \
	    -lcmocka -lm -o $@
PROGRAMS += $(IT_CMD)

test-integration: $(SIM) $(GOAL) $(PLANNERD) $(IT_SIM) $(IT_CMD)
	$(IT_SIM)
	$(IT_CMD)
	IMOABC_BIN=$(CURDIR)/$(BUILD)/bin IMOABC_IT_OUT=$(CURDIR)/$(BUILD)/integration \
	    tests/lcm/integration.sh

# tests/test_app_cli.c runs the LCM programs and the renderer with bad
# command lines (imoabc-plan has test_plan_cli).
$(BUILD)/tests/test_app_cli.o: CPPFLAGS += -DIMOABC_BIN_DIR='"$(BUILD)/bin"'
$(BUILD)/tests/test_app_cli: | $$(PLANNERD) $$(SIM) $$(GOAL) $$(RENDER_APP) $$(MAP_SERVER) \
    $$(PARAMS)

# ---- the whole system under injected faults (tests/lcm/faults.c) ----
#   make test-faults    hub and daemon killed mid-path, a request flood,
#                       oversized payloads; figures in $(BUILD)/faults.md
FAULTS_TEST     = $(BUILD)/tests/lcm/faults
FAULTS_TEST_OBJ = $(BUILD)/tests/lcm/faults.o
$(FAULTS_TEST_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(FAULTS_TEST_OBJ): | $$(LCM_GEN_STAMP)
$(FAULTS_TEST): $(FAULTS_TEST_OBJ) $(BUILD)/tests/lcm/lcmtest.o $$(LCM_LIB) $(LIB)
	$(CC) $(LDFLAGS) $^ $(LCM_LIBS) -lm -o $@
PROGRAMS += $(FAULTS_TEST)
.PHONY: test-faults
# Exit 77 of the test (no Java or lcm.jar) is reported as a skip, not a failure.
test-faults: $(FAULTS_TEST) $(SIM) $(GOAL) $$(PLANNERD)
	@rm -f $(BUILD)/faults.md; \
	$(FAULTS_TEST) --bin $(BUILD)/bin --work $(BUILD)/faults --out $(BUILD)/faults.md; rc=$$?; \
	if [ $$rc -eq 77 ]; then echo "test-faults: SKIPPED (no Java or lcm.jar)"; exit 0; fi; \
	[ -f $(BUILD)/faults.md ] && cat $(BUILD)/faults.md; exit $$rc

# ---- the map server: a map file on the map channel, like ROS's map_server ----
MAP_SERVER     = $(BUILD)/bin/imoabc-map-server
MAP_SERVER_OBJ = $(BUILD)/apps/imoabc-map-server.o $(BUILD)/apps/map_file.o
$(MAP_SERVER_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(MAP_SERVER_OBJ): | $(LCM_GEN_STAMP)
$(MAP_SERVER): $(MAP_SERVER_OBJ) $(CLI_OBJ) $(LCM_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(MAP_SERVER_OBJ) $(CLI_OBJ) $(LCM_LIB) $(LIB) $(LCM_LIBS) -lm -o $@
PROGRAMS += $(MAP_SERVER)

# ---- imoabc-params: changes a running daemon's parameters (planner_params_t) ----
PARAMS     = $(BUILD)/bin/imoabc-params
PARAMS_OBJ = $(BUILD)/apps/imoabc-params.o
$(PARAMS_OBJ): CPPFLAGS += $(LCM_CPPFLAGS)
$(PARAMS_OBJ): | $(LCM_GEN_STAMP)
$(PARAMS): $(PARAMS_OBJ) $(CLI_OBJ) $(LCM_LIB) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $(PARAMS_OBJ) $(CLI_OBJ) $(LCM_LIB) $(LIB) $(LCM_LIBS) -lm -o $@
PROGRAMS += $(PARAMS)
