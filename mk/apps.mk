# The option table every program parses its command line with (apps/cli.h).
# Linked into each program and into tests/test_cli.c.
CLI_OBJ = $(BUILD)/apps/cli.o
