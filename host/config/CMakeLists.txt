# The shipped data, found at run time relative to the program (data_dir.hpp):
# <prefix>/share/hri-motion when installed, build/<preset>/share/hri-motion in a build tree.
add_library(hri_data_dir STATIC data_dir.cpp)
target_link_libraries(hri_data_dir PUBLIC hri_host_includes PRIVATE hri_warnings)

# source file -> path inside share/hri-motion (the names in data_dir.hpp).
set(HRI_DATA_FILES
  ${PROJECT_SOURCE_DIR}/host/prediction/weights/lstm_hand_predictor.txt weights/lstm_hand_predictor.txt
  ${PROJECT_SOURCE_DIR}/host/robot/urdf/panda.urdf urdf/panda.urdf
  ${PROJECT_SOURCE_DIR}/host/plant/model/panda.xml mujoco/panda.xml
  ${CMAKE_CURRENT_SOURCE_DIR}/behaviours.toml behaviours.toml
  ${PROJECT_SOURCE_DIR}/host/study/study_analysis.py study/study_analysis.py
  ${PROJECT_SOURCE_DIR}/host/plot/hri_plot.py plot/hri_plot.py
  ${PROJECT_SOURCE_DIR}/host/sim/campaign/hri-array.sbatch campaign/hri-array.sbatch)
set(_ha ${PROJECT_SOURCE_DIR}/tests/data/human-assembly)
file(GLOB_RECURSE _ha_files RELATIVE ${_ha} CONFIGURE_DEPENDS ${_ha}/*)
foreach(f IN LISTS _ha_files)
  list(APPEND HRI_DATA_FILES ${_ha}/${f} human-assembly/${f})
endforeach()

set(HRI_DATA_BUILD_DIR ${CMAKE_BINARY_DIR}/share/hri-motion)
list(LENGTH HRI_DATA_FILES _n)
math(EXPR _last "${_n} - 1")
foreach(i RANGE 0 ${_last} 2)
  math(EXPR j "${i} + 1")
  list(GET HRI_DATA_FILES ${i} src)
  list(GET HRI_DATA_FILES ${j} dst)
  # Copied when configuring, again whenever the source changes (configure_file tracks it).
  configure_file(${src} ${HRI_DATA_BUILD_DIR}/${dst} COPYONLY)
  get_filename_component(dst_dir ${dst} DIRECTORY)
  install(FILES ${src} DESTINATION ${CMAKE_INSTALL_DATADIR}/hri-motion/${dst_dir} COMPONENT host)
endforeach()
