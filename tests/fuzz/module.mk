# tests/fuzz/module.mk - coverage-guided fuzzers (libFuzzer) of everything
# that reads outside input: the config, scenario, table and candump-line
# parsers, the CAN receive paths of pedalsim run and of ps-trainer's
# controller, and the simulator under any parameters and inputs
# (tests/fuzz/fuzz_*.c, each says what it feeds and checks).
#
#   $(BUILD)/fuzz/fuzz_NAME   one fuzzer: the core and the hosted code built
#                             by clang with ASan + UBSan and libFuzzer's
#                             coverage (FUZZ_CC, default clang)
#
# tests/test-fuzz.sh (make test) runs each for a fixed number of inputs from
# a fixed seed over its corpus tests/fuzz/corpus/NAME; `make fuzz` runs each
# for FUZZ_TIME seconds (default 60) into $(BUILD)/fuzz/corpus-NAME and
# keeps what it finds (a crash: $(BUILD)/fuzz/crash-*, see tests/fuzz/README.md).

FUZZ_CC ?= clang
# clang and its libFuzzer runtime (Debian: clang, libclang-rt-14-dev)
HAVE_FUZZ := $(shell command -v $(FUZZ_CC) >/dev/null 2>&1 && \
    test -f "$$($(FUZZ_CC) -print-file-name=libclang_rt.fuzzer-$$(uname -m).a)" && echo yes)
FUZZ_TIME ?= 60
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# The project's warnings, less two that only clang raises here: NAN is a
# float constant in its headers, and it wants printf-like helpers declared
# with a format attribute (not C99).
FUZZ_CFLAGS := $(WARN) -Wno-double-promotion -Wno-format-nonliteral $(FPFLAGS) -O1 -g \
    -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Itargets/linux -Ihil/trainer $(FUZZ_SAN)
FUZZ_SRC := $(sort $(wildcard tests/fuzz/fuzz_*.c))
FUZZ_NAMES := $(patsubst tests/fuzz/fuzz_%.c,%,$(FUZZ_SRC))
FUZZERS := $(patsubst tests/fuzz/%.c,$(BUILD)/fuzz/%,$(FUZZ_SRC))
FUZZ_LIB_SRC := $(CORE_SRC) $(HOSTLIB_SRC) hil/trainer/candump_line.c hil/trainer/tctl.c \
    hil/trainer/opts.c
FUZZ_LIB := $(BUILD)/fuzz/libfuzzed.a

$(BUILD)/fuzz/obj/%.o: %.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC fuzz $<")
	$(Q)$(FUZZ_CC) $(CPPFLAGS_ALL) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link -MMD -MP -c $< -o $@

$(FUZZ_LIB): $(patsubst %.c,$(BUILD)/fuzz/obj/%.o,$(FUZZ_LIB_SRC))
	@$(if $(Q),echo "  AR fuzz $@")
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/fuzz/fuzz_%: $(BUILD)/fuzz/obj/tests/fuzz/fuzz_%.o $(FUZZ_LIB)
	@$(if $(Q),echo "  LD fuzz $@")
	$(Q)$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer -o $@ $^ $(HOST_LDLIBS)

.PHONY: fuzz
ifeq ($(HAVE_FUZZ),yes)
TEST_DEPS += $(FUZZERS)
fuzz: $(FUZZERS)
	$(Q)for n in $(FUZZ_NAMES); do \
	    mkdir -p $(BUILD)/fuzz/corpus-$$n && \
	    echo "== fuzz_$$n: $(FUZZ_TIME) s" && \
	    $(BUILD)/fuzz/fuzz_$$n -max_total_time=$(FUZZ_TIME) -print_final_stats=1 \
	        -artifact_prefix=$(BUILD)/fuzz/ $$(cat tests/fuzz/corpus/$$n.options 2>/dev/null) \
	        $(BUILD)/fuzz/corpus-$$n tests/fuzz/corpus/$$n || exit 1; \
	done
else
fuzz:
	@echo "make fuzz: $(FUZZ_CC) or its libFuzzer runtime not found (tests/install-deps.sh installs both)" >&2; exit 1
endif
