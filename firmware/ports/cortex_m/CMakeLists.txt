# Bare-metal Cortex-M4F port: startup (vector table, FPU enable, .data/.bss, constructors),
# semihosting console + exit, linker script for qemu's mps2-an386. A board-support package
# replaces the linker script's memory map and supplies now(), CAN tx and rx (docs/deployment.md).
# OBJECT library so that the vector table is always linked.
add_library(hri_cortex_m_port OBJECT startup.cpp semihosting.cpp)
target_include_directories(hri_cortex_m_port PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hri_cortex_m_port PRIVATE hri_warnings hri_embedded_flags)
set(HRI_CORTEX_M_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld
    CACHE INTERNAL "linker script of the Cortex-M test image")

# hri_add_cortex_m_image(NAME SOURCES ... LIBS ...): a bare-metal ELF for mps2-an386. Linked with
# -nostdlib and only libc/libm/libgcc and no system-call library: anything that needed malloc
# would fail to link for want of _sbrk.
function(hri_add_cortex_m_image name)
  cmake_parse_arguments(I "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${I_SOURCES} $<TARGET_OBJECTS:hri_cortex_m_port>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${I_LIBS} hri_warnings hri_embedded_flags)
  target_link_options(${name} PRIVATE -nostdlib -T${HRI_CORTEX_M_LINKER_SCRIPT}
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map -Wl,--no-warn-rwx-segments)
  target_link_libraries(${name} PRIVATE -Wl,--start-group c m gcc -Wl,--end-group)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${HRI_CORTEX_M_LINKER_SCRIPT})
endfunction()
