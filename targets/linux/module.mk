# targets/linux/module.mk - a ThreadSanitizer copy of the CLI, for
# tests/test-tsan.sh: the threaded parts of the Linux target (optimize's
# worker pool and its SIGINT handling, run's log writer thread, its rings
# and the stop flag it shares with the signal handler) run under it.
#
#   $(BUILD)/tsan/pedalsim   (core + hosted code, -fsanitize=thread)
#
# Built for `make test` only when the compiler has the ThreadSanitizer
# runtime (libtsan); test-tsan.sh skips otherwise, saying so.

TSAN_FLAGS := -fsanitize=thread -fno-omit-frame-pointer
HAVE_TSAN := $(shell test -f "$$($(CC) -print-file-name=libtsan.so 2>/dev/null)" && echo yes)
TSAN_PEDALSIM := $(BUILD)/tsan/pedalsim
TSAN_CORE_OBJ := $(call core_obj,$(BUILD)/tsan)
TSAN_HOSTLIB_OBJ := $(call host_obj,$(BUILD)/tsan)

$(BUILD)/tsan/obj/src/%.o: src/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC tsan $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(CORE_CFLAGS) $(TSAN_FLAGS) -MMD -MP -c $< -o $@

$(BUILD)/tsan/obj/%.o: %.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC tsan $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(HOST_CFLAGS) $(TSAN_FLAGS) -MMD -MP -c $< -o $@

$(TSAN_PEDALSIM): $(BUILD)/tsan/obj/targets/linux/main.o $(TSAN_HOSTLIB_OBJ) $(TSAN_CORE_OBJ)
	@$(if $(Q),echo "  LD tsan $@")
	$(Q)$(CC) $(HOST_CFLAGS) $(TSAN_FLAGS) -o $@ -Wl,--start-group $^ -Wl,--end-group \
	    $(HOST_LDLIBS)

ifeq ($(HAVE_TSAN),yes)
TEST_DEPS += $(TSAN_PEDALSIM)
endif
