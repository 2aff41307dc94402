# Cortex-M4F test image: the executor core and protocol on the bare-metal target, run by
# qemu-system-arm -M mps2-an386 with semihosting (exit code = number of failed checks).
find_program(HRI_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
find_program(HRI_TIMEOUT timeout REQUIRED)
hri_add_cortex_m_image(hri_executor_image_test
  SOURCES executor_image_test.cpp
  LIBS hri_executor_core hri_protocol)
add_test(NAME hri_executor_image_test
         COMMAND ${HRI_TIMEOUT} 120 ${HRI_QEMU_SYSTEM_ARM} -M mps2-an386 -nographic -monitor none
                 -semihosting-config enable=on,target=native
                 -kernel $<TARGET_FILE:hri_executor_image_test>)
# The exit code decides; a FAIL line fails it too.
set_tests_properties(hri_executor_image_test PROPERTIES LABELS "unit;cross"
                     FAIL_REGULAR_EXPRESSION "FAIL")

# The fully linked image contains no allocator at all (no malloc family, no _sbrk, no new).
hri_add_heap_symbol_check(hri_executor_image_no_heap_symbols MODE any
  FILES $<TARGET_FILE:hri_executor_image_test>)
