# Sweep and report: unit tests (grid expansion, sweep-file errors, seed statistics,
# aggregation, executor flags and scripts, progress; no SUMO), the sweep's flag checks on the
# binary (unit), tiny end-to-end sweeps with the local and GNU parallel executors, interrupted
# sweeps and the same results across --jobs and executors (label sumo), a sweep through a
# single-node Slurm cluster the test starts (label slurm), and one through GNU parallel over ssh
# to an sshd on 127.0.0.1 the test starts (label ssh).
if(TARGET overtake_experiments)
  overtake_add_test(experiments_unit_test
    SOURCES sweep_spec_test.cc grid_test.cc point_validation_test.cc seed_statistics_test.cc aggregation_test.cc
            toml_text_test.cc executor_options_test.cc executor_scripts_test.cc progress_test.cc
            parallel_executor_test.cc gnuplot_test.cc report_claims_test.cc why_no_pass_test.cc
    LIBS overtake::experiments
    LABELS unit TIMEOUT 60)
  overtake_add_cli_test(experiments_sweep_cli_test SOURCES sweep_cli_test.cc LABELS unit TIMEOUT 60)
  overtake_add_cli_test(experiments_sweep_lock_test SOURCES sweep_lock_test.cc LIBS overtake::experiments
                        LABELS unit TIMEOUT 60)
  overtake_add_cli_test(experiments_sweep_sumo_test SOURCES sweep_end_to_end_test.cc LABELS sumo TIMEOUT 600)
  overtake_add_cli_test(experiments_sweep_executors_test SOURCES sweep_executors_test.cc LIBS overtake::experiments
                        LABELS sumo TIMEOUT 600)
  overtake_add_cli_test(experiments_sweep_interrupted_test SOURCES sweep_interrupted_test.cc
                        LIBS overtake::experiments LABELS sumo TIMEOUT 600)
  overtake_add_cli_test(experiments_sweep_determinism_test SOURCES sweep_determinism_test.cc
                        LABELS sumo TIMEOUT 600)
  overtake_add_cli_test(experiments_slurm_test SOURCES slurm_sweep_test.cc LABELS slurm TIMEOUT 600)
  overtake_add_cli_test(experiments_ssh_test SOURCES ssh_sweep_test.cc LIBS overtake::experiments
                        LABELS ssh TIMEOUT 300)
  # Where Slurm, or sshd, is not available the test calls GTEST_SKIP; CTest then reports it as skipped.
  set_tests_properties(experiments_slurm_test experiments_ssh_test PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()
