// osr: the one command-line program. See `osr --help` and README.md.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "osr/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"osr: sensor head software for an outdoor litter-picking robot (OSR-02)."};
  app.set_version_flag("--version", std::string("osr ") + OSR_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  osr::tools::add_demo_command(app);
  osr::tools::add_project_command(app);
  osr::tools::add_sim_command(app);
  osr::tools::add_urg_command(app);
  osr::tools::add_urg_emulator_command(app);
  osr::tools::add_train_command(app);
  osr::tools::add_detect_command(app);
  osr::tools::add_scan_command(app);
  osr::tools::add_stereo_command(app);
  osr::tools::add_track_command(app);
#ifdef OSR_HAVE_ROS
  osr::tools::add_ros_commands(app);
#endif
  osr::tools::add_run_command(app);
  CLI::App* eval = app.add_subcommand("eval", "Measure a method against ground truth");
  eval->require_subcommand(1);
  osr::tools::add_eval_detect_command(*eval);
  osr::tools::add_eval_scan_command(*eval);
  osr::tools::add_eval_stereo_command(*eval);
  osr::tools::add_eval_track_command(*eval);
  osr::tools::add_eval_pick_command(*eval);
  CLI::App* bench = app.add_subcommand("bench", "Time a method beside its baseline");
  bench->require_subcommand(1);
  osr::tools::add_bench_lrf_command(*bench);
  osr::tools::add_bench_sim_command(*bench);
  osr::tools::add_bench_detect_command(*bench);
  osr::tools::add_bench_scan_command(*bench);
  osr::tools::add_bench_stereo_command(*bench);
  osr::tools::add_bench_track_command(*bench);
#ifdef OSR_HAVE_ROS
  osr::tools::add_bench_ros_command(*bench);
#endif
  osr::tools::add_bench_pipeline_command(*bench);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // usage error
  } catch (const osr::Error& e) {
    // Everything osr throws (docs/errors.md): bad options, a violated precondition, a bad
    // file, a device that failed. One line, exit 1.
    std::fprintf(stderr, "osr: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    // What a library beneath osr throws (OpenCV, the allocator): the same one line.
    std::fprintf(stderr, "osr: %s\n", e.what());
    return 1;
  }
  return 0;
}
