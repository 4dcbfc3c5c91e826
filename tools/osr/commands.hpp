#pragma once
// One function per subcommand of `osr`, each in its own cmd_<name>.cpp. A subcommand's
// callback throws io::InputError for a user error (exit 1) and CLI::ValidationError for a
// usage error (exit 2).

#include <CLI/CLI.hpp>

namespace osr::tools {

void add_demo_command(CLI::App& app);
void add_project_command(CLI::App& app);
void add_scan_command(CLI::App& app);
void add_eval_scan_command(CLI::App& eval);
void add_bench_scan_command(CLI::App& bench);

// `osr eval <what>` and `osr bench <what>`: each method adds its own under these parents
// (created in main.cpp). Benchmarks report with app::BenchReport.

}  // namespace osr::tools
