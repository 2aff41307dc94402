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

# Static stack bounds from the call graph (-fcallgraph-info=su, tests/cmake/stack_depth.cmake): the
# executor step and the frame intake (a complete plan is validated there) on the MCU. Fails on
# recursion or an indirect call too (no static bound). Needs the objects: run after the build.
set(step_symbol _ZN3hri8firmware12ExecutorNode4stepEyRNS_8protocol10FrameQueueILj32EEERNS3_ILj8EEE)
set(host_frame_symbol _ZN3hri8firmware12ExecutorNode11onHostFrameERKNS_8protocol8CanFrameEy)
set(arm_frame_symbol _ZN3hri8firmware12ExecutorNode10onArmFrameERKNS_8protocol8CanFrameEy)
foreach(check IN ITEMS "step;${step_symbol};1024" "host_frame;${host_frame_symbol};6144"
                       "arm_frame;${arm_frame_symbol};512")
  list(GET check 0 what)
  list(GET check 1 symbol)
  list(GET check 2 limit)
  add_test(NAME hri_executor_${what}_stack_bound
           COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_BINARY_DIR} -DROOT=${symbol} -DLIMIT=${limit}
                   -P ${PROJECT_SOURCE_DIR}/tests/cmake/stack_depth.cmake)
  set_tests_properties(hri_executor_${what}_stack_bound PROPERTIES LABELS "unit;link")
endforeach()
