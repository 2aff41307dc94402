hri_add_test(prediction_filters_test SOURCES observation_history_test.cpp baseline_predictors_test.cpp
             LIBS hri_prediction LABELS unit)
hri_add_test(prediction_data_test SOURCES trajectory_test.cpp predictor_evaluation_test.cpp
             LIBS hri_prediction LABELS unit)
hri_add_test(prediction_lstm_test SOURCES lstm_weights_file_test.cpp lstm_trainer_test.cpp
             lstm_predictor_test.cpp
             LIBS hri_prediction_training hri_allocation_counter LABELS unit)
hri_add_benchmark(prediction_bench SOURCES prediction_bench.cpp LIBS hri_prediction)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Same GCC 12 / AVX-512 false positive as hri_prediction_training (Eigen dynamic products).
  target_compile_options(prediction_lstm_test PRIVATE -Wno-maybe-uninitialized)
endif()
