# Link-time heap check: cmake -DNM=<nm> -DMODE=undefined|any -DFILES="a|b|..." -P this file.
# Fails (message FATAL_ERROR, exit 1) when a file names a heap function:
#   malloc calloc realloc free (and aligned_alloc, posix_memalign, memalign),
#   operator new / new[] (_Znw*, _Zna*: _Znwm/_Znam on 64-bit, _Znwj/_Znaj on 32-bit),
#   operator delete / delete[] (_ZdlPv*, _ZdaPv*), __cxa_allocate_exception.
# MODE undefined: only undefined references count (static libraries: what they would pull in; a
# dynamic executable: what its own code and its statically linked parts call in the shared
# libraries, e.g. `_Znwm@GLIBCXX_3.4 U`: the @version suffix is ignored).
# MODE any: definitions count too, plus newlib's reentrant family (_malloc_r, _free_r, ...) and
# _sbrk / _sbrk_r: a fully linked bare-metal image must contain no allocator at all.
if(NOT NM OR NOT FILES OR NOT MODE MATCHES "^(undefined|any)$")
  message(FATAL_ERROR "usage: cmake -DNM=nm -DMODE=undefined|any -DFILES=\"a|b\" -P ${CMAKE_CURRENT_LIST_FILE}")
endif()
set(heap_regex
    "^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign|_Znw.*|_Zna.*|_ZdlPv.*|_ZdaPv.*|__cxa_allocate_exception)$")
if(MODE STREQUAL "any")
  set(heap_regex
      "^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign|_Znw.*|_Zna.*|_ZdlPv.*|_ZdaPv.*|__cxa_allocate_exception|_malloc_r|_calloc_r|_realloc_r|_free_r|_memalign_r|_sbrk|_sbrk_r)$")
endif()

string(REPLACE "|" ";" files "${FILES}")
set(found "")
foreach(file IN LISTS files)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "heap symbol check: ${file} does not exist")
  endif()
  execute_process(COMMAND ${NM} -P -g "${file}" OUTPUT_VARIABLE out ERROR_VARIABLE err
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "heap symbol check: ${NM} failed on ${file}: ${err}")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  set(member "${file}")
  set(symbols 0)
  foreach(line IN LISTS lines)
    if(line MATCHES "^(.*):$")  # archive member header: lib.a[obj.o]:
      set(member "${CMAKE_MATCH_1}")
      continue()
    endif()
    if(NOT line MATCHES "^([^ ]+) ([A-Za-z])")
      continue()
    endif()
    set(name "${CMAKE_MATCH_1}")
    set(type "${CMAKE_MATCH_2}")
    string(REGEX REPLACE "@.*$" "" name "${name}")
    math(EXPR symbols "${symbols} + 1")
    if(MODE STREQUAL "undefined" AND NOT type MATCHES "^[Uw]$")
      continue()
    endif()
    if(name MATCHES "${heap_regex}")
      list(APPEND found "${member}: ${name} (${type})")
    endif()
  endforeach()
  if(symbols EQUAL 0)
    message(FATAL_ERROR "heap symbol check: ${NM} listed no symbols in ${file}")
  endif()
  message(STATUS "${file}: ${symbols} global symbols read")
endforeach()
if(found)
  string(REPLACE ";" "\n  " found "${found}")
  message(FATAL_ERROR "heap symbols found (mode ${MODE}):\n  ${found}")
endif()
message(STATUS "no heap symbols (mode ${MODE}) in ${files}")
