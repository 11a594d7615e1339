# hil/deriv/module.mk - the probe that tests/test_derivation.py asks for the
# C model's equations of motion at given states, to compare them with the
# independent Lagrangian derivations in tests/deriv/ergometer_lagrange.py
# (ergometer, trainer) and tests/deriv/track_lagrange.py (track).
#
#   $(BUILD)/hil/deriv/probe   line protocol on stdin/stdout (see probe.c)

DERIV_PROBE := $(BUILD)/hil/deriv/probe

$(BUILD)/hil/deriv/%.o: hil/deriv/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(HOST_CFLAGS) -MMD -MP -c $< -o $@

$(DERIV_PROBE): $(BUILD)/hil/deriv/probe.o $(LIBCORE)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(HOST_CFLAGS) -o $@ $^ $(HOST_LDLIBS)

.PRECIOUS: $(BUILD)/hil/deriv/%.o

TEST_DEPS += $(DERIV_PROBE)
