# The option table every program parses its command line with (apps/cli.h).
# Linked into each program and into tests/test_cli.c.
CLI_OBJ = $(BUILD)/apps/cli.o
# tests/test_cli.c: the table's parser and --help against hand-worked cases.
TEST_OBJS_test_cli = $(CLI_OBJ)
