# NSGA-II and MO-PSO baselines (src/core/planners/nsga2.c, src/core/planners/mopso.c are
# picked up by mk/core.mk; docs/baselines.md). Their tests count heap calls
# during step through link-time wrappers.
TEST_LDFLAGS_test_nsga2 = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free
TEST_LDFLAGS_test_mopso = -Wl,--wrap=malloc -Wl,--wrap=calloc -Wl,--wrap=realloc -Wl,--wrap=free
