# Hand-motion prediction: predictor interface, baselines, encoder-decoder LSTM, evaluation.
add_library(hri_prediction
  observation_history.cpp
  baseline_predictors.cpp
  kalman_predictors.cpp
  measurement_noise.cpp
  lstm_network.cpp
  lstm_predictor.cpp
  lstm_weights_file.cpp
  trajectory.cpp
  covering_predictor.cpp
  expert_selection_predictor.cpp
  motion_gated_predictor.cpp
  predictor_evaluation.cpp
  predictor_factory.cpp)
# zlib: the VR pick-and-place recordings are gzip-compressed csv (read in place, no unpacking).
find_package(ZLIB REQUIRED)
target_link_libraries(hri_prediction PUBLIC hri_host_includes Eigen3::Eigen
                      PRIVATE hri_warnings ZLIB::ZLIB)

# The trainer (own backpropagation through time) and its program.
add_library(hri_prediction_training training/lstm_trainer.cpp training/synthetic_reaches.cpp)
target_link_libraries(hri_prediction_training PUBLIC hri_prediction PRIVATE hri_warnings)

find_package(CLI11 REQUIRED)
add_executable(hri-train-predictor training/train_predictor_main.cpp)
target_link_libraries(hri-train-predictor PRIVATE hri_prediction_training hri_common hri_data_dir hri_cli
                                          hri_warnings)

# GCC 12 with -march=native (AVX-512) reports false '(maybe-)uninitialized' inside
# avx512fintrin.h (GCC bug 105593: the _mm512_undefined_* intrinsics) for Eigen's vectorised exp
# and dynamic-size products. Silenced only where those are used.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hri_prediction_training PRIVATE -Wno-maybe-uninitialized)
  set_source_files_properties(lstm_network.cpp PROPERTIES
                              COMPILE_OPTIONS "-Wno-uninitialized;-Wno-maybe-uninitialized")
endif()

# Diagnostic: how much of the recorded motion is predictable at all (docs/prediction.md).
add_executable(hri-predictability-bound analysis/predictability_bound_main.cpp)
target_link_libraries(hri-predictability-bound PRIVATE hri_prediction hri_common hri_data_dir hri_cli
                                               hri_warnings)

