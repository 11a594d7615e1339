# pedalsim - one Makefile, out-of-tree build (BUILD=build by default),
# incremental (gcc -MMD dependency files) and -j safe. `make V=1` shows commands.
#
#   make          everything this machine can build (host core, CLI, tests,
#                 cross-compiled core when arm-none-eabi-gcc exists)
#   make test     install missing test packages, build, run every test
#   make lint     cppcheck + clang-tidy over the C sources (must be clean)
#   make bench    benchmarks that print figures (never timed tests)
#   make run      the main job on the built-in defaults
#   make cross    the core for Cortex-M7 (fpv5-d16, hard float)
#   make clean
#
# Layout: src/ is the freestanding core (libpedalsim.a), include/pedalsim/ its
# public headers, targets/<name>/ one folder per platform or executable,
# hil/ the CAN database and HIL tools, tests/ everything that checks.
# Platform and tool folders add their own rules in targets/*/module.mk,
# hil/*/module.mk and tests/*/module.mk (the fuzzers), included below.

BUILD ?= build
V ?= 0
Q := $(if $(filter 1,$(V)),,@)
CC ?= gcc
AR ?= ar
CROSS_CC ?= arm-none-eabi-gcc
CROSS_AR ?= arm-none-eabi-ar
PYTHON ?= /usr/bin/python3

# One floating-point policy everywhere: IEEE double, no FMA contraction, so the
# host and the targets compute the same bits (see README, "Numerics"). GCC's
# vectorizer fuses multiplies and adds even under -ffp-contract=off once the ISA
# has FMA (-march=native here: a vfmsubadd132pd in model_project.o, and the track
# start's velocities differed from the first step), so it is off too
# (tests/test-no-fma.sh builds the core for an FMA ISA and looks).
FPFLAGS := -ffp-contract=off -fno-tree-vectorize -fno-math-errno -fno-trapping-math
WARN := -std=c99 -pedantic -Wall -Wextra -Werror -Wconversion -Wsign-conversion \
        -Wshadow -Wdouble-promotion -Wstrict-prototypes -Wmissing-prototypes \
        -Wcast-qual -Wundef -Wcast-align -Wpointer-arith -Wwrite-strings -Wvla \
        -Wformat=2 -Wmissing-declarations -Wredundant-decls -Wnested-externs \
        -Wold-style-definition -Wfloat-conversion
OPT ?= -O2 -g
# Link-time optimisation of the host programs that run the model at length
# (pedalsim, the benchmarks): inlining across files, with the same bits (the
# floating-point flags above apply at the link too; tests/test-cli-model.sh
# replays the committed tables, written without LTO, to their distances).
# The objects are fat: they also carry the ordinary code, which every other
# program links as before. With LTO the host objects get no .su files (the
# stack figures come from tests/bench-model-stack.sh). `make LTO=` builds
# without it.
LTO ?= -flto=auto -ffat-lto-objects
CPPFLAGS_ALL := -Iinclude

# The core: freestanding, no libc, no stack protector (a libc symbol).
CORE_CFLAGS := $(WARN) $(FPFLAGS) $(OPT) -ffreestanding -fno-stack-protector -fno-common
# Hosted code (targets/linux, hil tools, tests): libc + POSIX allowed.
HOST_CFLAGS := $(WARN) $(FPFLAGS) $(OPT) -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -fno-common
HOST_LDLIBS := -lm -lpthread
# Tests are hosted code too, with the harness' own include folder.
TEST_CFLAGS := $(HOST_CFLAGS) -Itests -Wno-missing-prototypes -Wno-missing-declarations

SAN := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer

CORE_SRC := $(sort $(wildcard src/*.c src/*/*.c))
HOSTLIB_SRC := $(sort $(filter-out targets/linux/main.c,$(wildcard targets/linux/*.c)))
TEST_SRC := $(sort $(wildcard tests/test_*.c))
BENCH_SRC := $(sort $(wildcard tests/bench_*.c))

# --- object lists (one object tree per flavour) ------------------------------
core_obj = $(patsubst %.c,$(1)/obj/%.o,$(CORE_SRC))
host_obj = $(patsubst %.c,$(1)/obj/%.o,$(HOSTLIB_SRC))

CORE_OBJ := $(call core_obj,$(BUILD))
HOSTLIB_OBJ := $(call host_obj,$(BUILD))
ASAN_CORE_OBJ := $(call core_obj,$(BUILD)/asan)
ASAN_HOSTLIB_OBJ := $(call host_obj,$(BUILD)/asan)

LIBCORE := $(BUILD)/libpedalsim.a
LIBHOST := $(BUILD)/libpshost.a
ASAN_LIBCORE := $(BUILD)/asan/libpedalsim.a
ASAN_LIBHOST := $(BUILD)/asan/libpshost.a
PEDALSIM := $(BUILD)/pedalsim
TESTS := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))
ASAN_TESTS := $(patsubst tests/%.c,$(BUILD)/asan/tests/%,$(TEST_SRC))
BENCHES := $(patsubst tests/%.c,$(BUILD)/tests/%,$(BENCH_SRC))

HAVE_CROSS := $(shell command -v $(CROSS_CC) >/dev/null 2>&1 && echo yes)

# Platform / tool folders contribute their own rules and may append to
# TEST_DEPS, BENCH_DEPS, CROSS_DEPS and RUN_DEPS (included here, before the
# rules that use them as prerequisites).
include $(sort $(wildcard targets/*/module.mk hil/*/module.mk tests/*/module.mk))

.PHONY: all test check lint bench run cross clean deps tests-build print-core-cflags
# A recipe that fails after writing its target (the Cortex-M7 link, then its
# size report) must not leave the target behind for the next run to trust.
.DELETE_ON_ERROR:
.DEFAULT_GOAL := all

all: $(LIBCORE) $(PEDALSIM) $(TESTS) $(BENCHES) $(TEST_DEPS) $(BENCH_DEPS) $(if $(HAVE_CROSS),cross)

# --- core (freestanding) ------------------------------------------------------
$(BUILD)/obj/src/%.o: src/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(CORE_CFLAGS) $(LTO) -fstack-usage -MMD -MP -c $< -o $@

$(BUILD)/asan/obj/src/%.o: src/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC asan $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(CORE_CFLAGS) $(SAN) -MMD -MP -c $< -o $@

# --- hosted objects (targets/, hil/) -------------------------------------------
$(BUILD)/obj/%.o: %.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(HOST_CFLAGS) $(LTO) -MMD -MP -c $< -o $@

$(BUILD)/asan/obj/%.o: %.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC asan $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(HOST_CFLAGS) $(SAN) -MMD -MP -c $< -o $@

# --- libraries ------------------------------------------------------------------
$(LIBCORE): $(CORE_OBJ)
	@mkdir -p $(@D)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(LIBHOST): $(HOSTLIB_OBJ)
	@mkdir -p $(@D)
	@$(if $(Q),echo "  AR      $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(ASAN_LIBCORE): $(ASAN_CORE_OBJ)
	@mkdir -p $(@D)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(ASAN_LIBHOST): $(ASAN_HOSTLIB_OBJ)
	@mkdir -p $(@D)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

# --- the CLI ----------------------------------------------------------------------
# The two libraries reference each other (the core calls the port's
# ps_assert_failed in libpshost), hence the link group.
$(PEDALSIM): $(BUILD)/obj/targets/linux/main.o $(LIBHOST) $(LIBCORE)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(HOST_CFLAGS) $(LTO) -o $@ -Wl,--start-group $^ -Wl,--end-group $(HOST_LDLIBS)

# --- tests and benchmarks ---------------------------------------------------------
$(BUILD)/tests/%.o: tests/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(TEST_CFLAGS) -MMD -MP -c $< -o $@

$(BUILD)/tests/%: $(BUILD)/tests/%.o $(LIBHOST) $(LIBCORE)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(TEST_CFLAGS) $(LINK_LTO) -o $@ -Wl,--start-group $^ -Wl,--end-group $(HOST_LDLIBS)

# the benchmarks time what pedalsim runs: linked as it is (LTO above)
$(BENCHES): LINK_LTO = $(LTO)

$(BUILD)/asan/tests/%.o: tests/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC asan $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(TEST_CFLAGS) $(SAN) -MMD -MP -c $< -o $@

$(BUILD)/asan/tests/%: $(BUILD)/asan/tests/%.o $(ASAN_LIBHOST) $(ASAN_LIBCORE)
	@$(if $(Q),echo "  LD asan $@")
	$(Q)$(CC) $(TEST_CFLAGS) $(SAN) -o $@ -Wl,--start-group $^ -Wl,--end-group $(HOST_LDLIBS)

.PRECIOUS: $(BUILD)/tests/%.o $(BUILD)/asan/tests/%.o

# Everything the test run needs, built first (so `make -j test` is safe);
# module.mk files append their own binaries to TEST_DEPS.
tests-build: $(LIBCORE) $(PEDALSIM) $(TESTS) $(ASAN_TESTS) $(TEST_DEPS) $(if $(HAVE_CROSS),cross)

deps:
	$(Q)sh tests/install-deps.sh

# `make test` installs what is missing (apt-get, idempotent), then builds,
# then runs every check; the last line is "N passed, M failed".
test: deps
	$(Q)$(MAKE) --no-print-directory tests-build
	$(Q)BUILD=$(BUILD) PYTHON=$(PYTHON) bash tests/run-tests.sh

check: test

bench: $(LIBCORE) $(PEDALSIM) $(BENCHES) $(BENCH_DEPS)
	$(Q)BUILD=$(BUILD) bash tests/run-bench.sh

# --- static analysis -----------------------------------------------------------------
# Every C file of the project; tests/lint.sh picks each folder's flags
# (freestanding core and Cortex-M7 port, hosted Linux tools).
LINT_SRC := $(CORE_SRC) $(sort $(wildcard targets/*/*.c targets/*/tools/*.c hil/*/*.c))
lint:
	$(Q)BUILD=$(BUILD) bash tests/lint.sh $(LINT_SRC)

# --- cross-compiled core (Cortex-M7, double-precision FPU) -----------------------------
CROSS_FLAGS := -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb
CROSS_CORE_OBJ := $(patsubst %.c,$(BUILD)/cm7/obj/%.o,$(CORE_SRC))
CROSS_LIBCORE := $(BUILD)/cm7/libpedalsim.a

$(BUILD)/cm7/obj/%.o: %.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC cm7  $<")
	$(Q)$(CROSS_CC) $(CPPFLAGS_ALL) $(CORE_CFLAGS) $(CROSS_FLAGS) -fstack-usage \
	    -ffunction-sections -fdata-sections -MMD -MP -c $< -o $@

$(CROSS_LIBCORE): $(CROSS_CORE_OBJ)
	@mkdir -p $(@D)
	@$(if $(Q),echo "  AR cm7  $@")
	$(Q)rm -f $@ && $(CROSS_AR) rcs $@ $^

ifeq ($(HAVE_CROSS),yes)
cross: $(CROSS_LIBCORE) $(CROSS_DEPS)
else
cross:
	@echo "cross: $(CROSS_CC) not found (Debian package gcc-arm-none-eabi); skipped"
endif

# --- the main job ------------------------------------------------------------------------
RUN_CMD ?= $(PEDALSIM) sim --model track --table builtin && $(PEDALSIM) plot --table builtin:track --table builtin:ergometer --out $(BUILD)/figures
run: $(PEDALSIM) $(RUN_DEPS)
	$(Q)$(RUN_CMD)

clean:
	rm -rf $(BUILD)

# The core's compile flags, for scripts that compile a core file as the
# build does (tests/test-no-fma.sh, tests/bench-model-stack.sh).
print-core-cflags:
	@echo $(CORE_CFLAGS)


-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
