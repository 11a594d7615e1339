# hil/trainer/module.mk - ps-trainer, the reference smart-trainer controller
# (hil/trainer/main.c and the files it wires, README.md lists them; control
# logic tctl.c, laws in the core's trainer_ctl).
#
#   $(BUILD)/ps-trainer         the controller (SocketCAN, or --stdio)
#   $(BUILD)/asan/ps-trainer    the same with ASan + UBSan (host tests)
#
# Its tests: tests/test_trainer_cli.py (host, --stdio) and
# tests/test-trainer-vm.sh (closed loop with pedalsim run on vcan).

TRAINER_SRC := hil/trainer/main.c hil/trainer/opts.c hil/trainer/out_check.c \
    hil/trainer/meas.c hil/trainer/run_bus.c hil/trainer/run_stdio.c \
    hil/trainer/tctl.c hil/trainer/candump_line.c
PS_TRAINER := $(BUILD)/ps-trainer
ASAN_PS_TRAINER := $(BUILD)/asan/ps-trainer

$(PS_TRAINER): $(patsubst %.c,$(BUILD)/obj/%.o,$(TRAINER_SRC)) $(LIBHOST) $(LIBCORE)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(HOST_CFLAGS) -o $@ -Wl,--start-group $^ -Wl,--end-group $(HOST_LDLIBS)

$(ASAN_PS_TRAINER): $(patsubst %.c,$(BUILD)/asan/obj/%.o,$(TRAINER_SRC)) $(ASAN_LIBHOST) $(ASAN_LIBCORE)
	@mkdir -p $(@D)
	@$(if $(Q),echo "  LD asan $@")
	$(Q)$(CC) $(HOST_CFLAGS) $(SAN) -o $@ -Wl,--start-group $^ -Wl,--end-group $(HOST_LDLIBS)

all: $(PS_TRAINER)
TEST_DEPS += $(PS_TRAINER) $(ASAN_PS_TRAINER)
BENCH_DEPS += $(PS_TRAINER)
