# imoabc - top-level build.
#
#   make            library, programs and tests (build/)
#   make test       run the unit tests
#   make deps       install the Debian packages the project needs (when missing)
#   make SAN=1      build into build-san/ with AddressSanitizer + UBSan
#   make install    PREFIX=/usr/local DESTDIR= : headers, libimoabc.a, imoabc.pc,
#                   CMake package config, programs
#
# Each module adds its sources, programs and tests in mk/<module>.mk.

PREFIX  ?= /usr/local
DESTDIR ?=
CC      ?= cc
# -O3: the traversal and search loops gain 5-7 % over -O2 (make bench-core,
# side by side); results are bit-identical, as no fast-math is involved.
# -fno-tree-slp-vectorize: GCC 12 packs pairs of doubles (a point passed in
# two registers and spilled) into one 16-byte load right after two 8-byte
# stores, which stalls store forwarding on every segment lookup; without
# it bench-core runs 4-8 % faster (16 paired rounds), bit-identical results.
OPT     ?= -O3 -g -fno-tree-slp-vectorize

ifeq ($(SAN),1)
BUILD   ?= build-san
SANFLAGS = -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer \
           -fno-sanitize-recover=all
else
BUILD   ?= build
SANFLAGS =
endif

WARN     = -std=c99 -Wall -Wextra -Wpedantic -Werror -Wshadow -Wstrict-prototypes \
           -Wmissing-prototypes -Wconversion -Wno-sign-conversion
CPPFLAGS = -Iinclude -Isrc -D_POSIX_C_SOURCE=200809L
CFLAGS   = $(OPT) $(WARN) $(SANFLAGS) $(EXTRA_CFLAGS)
LDFLAGS  = $(SANFLAGS) $(EXTRA_LDFLAGS)

LIB        = $(BUILD)/libimoabc.a
PROGRAMS   =
TESTS      =
BENCH_TARGETS =
# Where a benchmark writes its table. Run alone (make bench-lcm), under
# build/, so trying one never rewrites the tracked tables; make bench, or
# BENCH_DIR=docs/bench, updates docs/bench.
BENCH_DIR ?= $(BUILD)/bench
DEBIAN_PACKAGES = build-essential pkg-config libcmocka-dev

.PHONY: all lib programs tests test deps clean bench bench-doc
.SECONDEXPANSION:

all: lib programs tests

include $(sort $(wildcard mk/*.mk))

lib: $(LIB)
programs: $(PROGRAMS)
tests: $(TESTS)

# Run every unit test; a failing binary fails the target but the others still run.
test: tests
	@fail=0; for t in $(TESTS); do \
	    echo "== $$t"; \
	    ( cd $(CURDIR) && $$t ) || fail=1; \
	done; \
	if [ $$fail -ne 0 ]; then echo "some tests FAILED"; exit 1; fi; \
	echo "all test binaries passed"

# Every module's benchmark writes $(BENCH_DIR)/<name>.md; docs/benchmarks.md
# is the concatenation of docs/bench, so numbers in one file were measured
# in one run.
bench:
	@$(MAKE) --no-print-directory BENCH_DIR=docs/bench $(BENCH_TARGETS)
	@$(MAKE) --no-print-directory bench-doc

# docs/benchmarks.md from the sections the benchmarks wrote.
bench-doc:
	@{ echo "# Benchmarks"; echo; \
	   echo "Written by \`make bench\` on $$(date -u +%Y-%m-%d) on $$(nproc) cores ($$(uname -m))."; \
	   echo "Wall-clock numbers are medians over repeated runs measured in one session;"; \
	   echo "the machine is shared, so compare ratios within a table, not across days."; echo; \
	   for f in docs/bench/*.md; do cat $$f; echo; done; } > docs/benchmarks.md
	@echo "wrote docs/benchmarks.md"

# Install the Debian packages the modules declared, only those missing.
deps:
	@missing=""; for p in $(sort $(DEBIAN_PACKAGES)); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' \
	        || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	    echo "installing:$$missing"; \
	    SUDO=""; [ "$$(id -u)" -eq 0 ] || SUDO=sudo; \
	    $$SUDO apt-get update -qq && \
	    DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	else echo "all Debian packages present"; fi

# The test helpers (tests/support, tests/lcm) are for the tests and the fuzz
# targets; the library and the programs never see them.
$(BUILD)/tests/%.o $(BUILD)/fuzz/%.o: CPPFLAGS += -Itests

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(CFLAGS_$(subst /,_,$(dir $<))) -MMD -MP -c $< -o $@

clean:
	rm -rf build build-san build-arm

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
