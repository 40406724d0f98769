# overtake_experiments: parameter sweeps over `overtake simulate` (grid expansion, point
# validation, local / GNU parallel / Slurm execution, progress, sweep.json) and their
# reports (summary and seed aggregate CSVs, gnuplot figures, report.md). Needs the
# simulation layer's settings.
overtake_add_library(overtake_experiments overtake::experiments
  SOURCES sweep/sweep_spec.cc sweep/toml_text.cc sweep/grid.cc sweep/point_validation.cc sweep/point_status.cc
          sweep/point_folder.cc sweep/process.cc sweep/shell_line.cc sweep/local_executor.cc sweep/joblog.cc
          sweep/parallel_executor.cc sweep/slurm_script.cc sweep/executor_options.cc sweep/progress.cc
          sweep/sweep_manifest.cc sweep/sweep_plan.cc sweep/folder_lock.cc
          report/run_metrics.cc report/seed_statistics.cc report/sweep_table.cc
          report/seed_aggregation.cc report/gnuplot.cc report/sweep_figures.cc report/report_markdown.cc report/why_no_pass.cc
          report/sweep_report.cc report/run_report.cc report/report_claims.cc report/solve_distribution.cc
  DEPS overtake::config overtake::io overtake::sim_core overtake::solver_config nlohmann_json::nlohmann_json
  PRIVATE_DEPS PkgConfig::TOMLPP)
target_compile_definitions(overtake_experiments PRIVATE OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
