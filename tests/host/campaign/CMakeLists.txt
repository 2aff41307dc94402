hri_add_test(campaign_test SOURCES binomial_interval_test.cpp shard_merge_test.cpp
             LIBS hri_campaign)
hri_add_test(campaign_cli_test SOURCES campaign_cli_test.cpp LIBS hri_campaign)
target_compile_definitions(campaign_cli_test PRIVATE HRI_CLI="$<TARGET_FILE:hri>")
add_dependencies(campaign_cli_test hri)
# A real single-node Slurm (slurmctld, slurmd, munge) runs a 2x2 sweep as 4 array tasks; needs
# root and slurm-wlm + munge (dev.sh installs them). Label slurm: not run under ASan.
add_test(NAME slurm_sweep_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:hri>
                 ${CMAKE_CURRENT_BINARY_DIR}/slurm_sweep_test)
set_tests_properties(slurm_sweep_test PROPERTIES LABELS "slurm" TIMEOUT 240 SKIP_RETURN_CODE 77
                                                 RUN_SERIAL TRUE)
