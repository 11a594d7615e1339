# hil/vm/module.mk - programs that run where vcan works: inside the test VM
# (hil/vm/run-in-vm.sh) or natively on a host whose kernel has vcan. They are
# not tests/test_*.c programs on purpose: on a kernel without CAN they cannot
# run, so tests/test-vm-smoke.sh and tests/bench-vcan.sh run them in the VM.
#
#   $(BUILD)/hil/vm/vcan_smoke        functional SocketCAN check (make test)
#   $(BUILD)/asan/hil/vm/vcan_smoke   the same with ASan + UBSan (make test)
#   $(BUILD)/hil/vm/vcan_bench        sustained vcan frame rate without drops (make bench;
#                                     make test checks its option errors)

VM_PROGS := $(BUILD)/hil/vm/vcan_smoke $(BUILD)/hil/vm/vcan_bench
VM_SOCK_OBJ := $(BUILD)/hil/vm/vcan_sock.o

$(BUILD)/hil/vm/%.o: hil/vm/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC      $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(TEST_CFLAGS) -MMD -MP -c $< -o $@

$(VM_PROGS): $(BUILD)/hil/vm/%: $(BUILD)/hil/vm/%.o $(VM_SOCK_OBJ)
	@$(if $(Q),echo "  LD      $@")
	$(Q)$(CC) $(TEST_CFLAGS) -o $@ $^ $(HOST_LDLIBS)

$(BUILD)/asan/hil/vm/%.o: hil/vm/%.c
	@mkdir -p $(@D)
	@$(if $(Q),echo "  CC asan $<")
	$(Q)$(CC) $(CPPFLAGS_ALL) $(TEST_CFLAGS) $(SAN) -MMD -MP -c $< -o $@

$(BUILD)/asan/hil/vm/vcan_smoke: $(BUILD)/asan/hil/vm/vcan_smoke.o $(BUILD)/asan/hil/vm/vcan_sock.o
	@$(if $(Q),echo "  LD asan $@")
	$(Q)$(CC) $(TEST_CFLAGS) $(SAN) -o $@ $^ $(HOST_LDLIBS)

.PRECIOUS: $(BUILD)/hil/vm/%.o $(BUILD)/asan/hil/vm/%.o

TEST_DEPS += $(BUILD)/hil/vm/vcan_smoke $(BUILD)/asan/hil/vm/vcan_smoke $(BUILD)/hil/vm/vcan_bench
BENCH_DEPS += $(BUILD)/hil/vm/vcan_bench
