hri_add_test(prediction_filters_test SOURCES observation_history_test.cpp baseline_predictors_test.cpp
             kalman_predictors_test.cpp
             LIBS hri_prediction LABELS unit)
hri_add_test(prediction_data_test SOURCES trajectory_test.cpp predictor_evaluation_test.cpp
             LIBS hri_prediction LABELS unit)
hri_add_test(prediction_lstm_test SOURCES lstm_weights_file_test.cpp lstm_trainer_test.cpp
             lstm_predictor_test.cpp synthetic_reaches_test.cpp covering_predictor_test.cpp
             expert_selection_predictor_test.cpp
             LIBS hri_prediction_training hri_allocation_counter LABELS unit)
hri_add_benchmark(prediction_bench SOURCES prediction_bench.cpp LIBS hri_prediction)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Same GCC 12 / AVX-512 false positive as hri_prediction_training (Eigen dynamic products).
  target_compile_options(prediction_lstm_test PRIVATE -Wno-maybe-uninitialized)
endif()

# The hri predict-eval command end to end (csv input, JSON report) and a bad flag.
if(TARGET hri)
  add_test(NAME hri_predict_eval_csv
           COMMAND hri predict-eval --data ${PROJECT_SOURCE_DIR}/tests/data/prediction/right_wrist_human2_task1.csv
                   --format csv --horizon-s 1.0 --report ${CMAKE_CURRENT_BINARY_DIR}/predict_eval.json)
  set_tests_properties(hri_predict_eval_csv PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "zero +[0-9.]+.*cv +[0-9.]+.*ca +[0-9.]+.*kcv +[0-9.]+.*imm +[0-9.]+.*lstm +[0-9.]+.*lstm\\+cv +[0-9.]+")
  # Two data sets of different formats and rates (15 Hz csv, the held-out 90 Hz VR trial): one
  # table each and the leave-one-data-set-out summary.
  add_test(NAME hri_predict_eval_two_sets
           COMMAND hri predict-eval --data ${PROJECT_SOURCE_DIR}/tests/data/prediction/right_wrist_human2_task1.csv
                   --data ${PROJECT_SOURCE_DIR}/tests/data/vr-pick-place --predictor zero,imm,lstm+cv
                   --report ${CMAKE_CURRENT_BINARY_DIR}/predict_eval_two.json)
  set_tests_properties(hri_predict_eval_two_sets PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "vr-pick-place; 1 trajectories.*imm +[0-9.]+.*leave-one-data-set-out")
  # The expert selection (its default experts include the LSTM: the weights must be loaded for a
  # name without "lstm" in it) and the anchored cover, on the 15 Hz csv.
  add_test(NAME hri_predict_eval_select
           COMMAND hri predict-eval --data ${PROJECT_SOURCE_DIR}/tests/data/prediction/right_wrist_human2_task1.csv
                   --format csv --predictor zero,select,select^cv,lstm^cv)
  set_tests_properties(hri_predict_eval_select PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "select +[0-9.]+.*select\\^cv +[0-9.]+.*lstm\\^cv +[0-9.]+")
  add_test(NAME hri_predict_eval_bad_horizon
           COMMAND hri predict-eval --data ${PROJECT_SOURCE_DIR}/tests/data/prediction/right_wrist_human2_task1.csv
                   --format csv --horizon-s 0.25)
  set_tests_properties(hri_predict_eval_bad_horizon PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "not a multiple of 0.1")
  add_test(NAME hri_predict_eval_bad_weights
           COMMAND hri predict-eval --data ${PROJECT_SOURCE_DIR}/tests/data/prediction/right_wrist_human2_task1.csv
                   --format csv --weights ${PROJECT_SOURCE_DIR}/tests/data/prediction/right_wrist_human2_task1.csv)
  set_tests_properties(hri_predict_eval_bad_weights PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "not an hri LSTM weights file")
endif()

# hri-predictability-bound end to end (a sparse kNN to stay fast) and an unknown person.
if(TARGET hri-predictability-bound)
  add_test(NAME hri_predictability_bound_runs
           COMMAND hri-predictability-bound --knn-stride 50)
  set_tests_properties(hri_predictability_bound_runs PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "linear, fitted on Human1 +[0-9.]+ +[0-9.]+ +-?[0-9.]+%.*kNN k=30, from Human2 \\(other recordings\\) +[0-9.]+")
  add_test(NAME hri_predictability_bound_unknown_person
           COMMAND hri-predictability-bound --test-person Human9)
  set_tests_properties(hri_predictability_bound_unknown_person PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "too few instants \\(.*0 Human9\\)")
endif()
hri_add_test(prediction_gate_test SOURCES motion_gated_predictor_test.cpp
             LIBS hri_prediction hri_allocation_counter LABELS unit)
