#pragma once
// One function per subcommand of `osr`, each in its own cmd_<name>.cpp. A subcommand's
// callback throws io::InputError for a user error (exit 1) and CLI::ValidationError for a
// usage error (exit 2).

#include <CLI/CLI.hpp>

namespace osr::tools {

void add_demo_command(CLI::App& app);
void add_project_command(CLI::App& app);
void add_urg_command(CLI::App& app);
void add_urg_emulator_command(CLI::App& app);
void add_bench_lrf_command(CLI::App& bench);
void add_train_command(CLI::App& app);
void add_detect_command(CLI::App& app);
void add_scan_command(CLI::App& app);
void add_eval_scan_command(CLI::App& eval);
void add_bench_scan_command(CLI::App& bench);

// `osr eval <what>` and `osr bench <what>`: each method adds its own under these parents
// (created in main.cpp). Benchmarks report with eval::BenchReport.
void add_eval_detect_command(CLI::App& eval);
void add_bench_detect_command(CLI::App& bench);

// osr sim scene|templates|sequence (cmd_sim.cpp); osr bench sim (cmd_bench_sim.cpp).
void add_sim_command(CLI::App& app);
void add_bench_sim_command(CLI::App& bench);

// osr stereo (cmd_stereo.cpp); osr eval stereo; osr bench stereo (issue 13).
void add_stereo_command(CLI::App& app);
void add_eval_stereo_command(CLI::App& eval);
void add_bench_stereo_command(CLI::App& bench);
// osr track, osr eval track, osr bench track (issue 12).
void add_track_command(CLI::App& app);
void add_eval_track_command(CLI::App& eval);
void add_bench_track_command(CLI::App& bench);
// osr eval pick, osr bench pipeline (issue 14; osr demo runs the same pipeline).
void add_eval_pick_command(CLI::App& eval);
void add_bench_pipeline_command(CLI::App& bench);

// ROS 1 (issue 17): osr ros, osr record; built when OSR_WITH_ROS found the packages.
void add_ros_commands(CLI::App& app);
void add_bench_ros_command(CLI::App& bench);
// osr run --head hw|emulated (issue 16).
void add_run_command(CLI::App& app);

}  // namespace osr::tools
