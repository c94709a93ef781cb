// Each `holostep` subcommand lives in its own cmd_<name>.cpp and registers itself here.
#pragma once

#include <CLI/CLI.hpp>

namespace holostep::cli {

// Each function adds one subcommand to `app`; its callback sets `exit_code`.
void register_inspect(CLI::App& app, int& exit_code);
void register_convert(CLI::App& app, int& exit_code);
void register_synth(CLI::App& app, int& exit_code);
void register_analyze(CLI::App& app, int& exit_code);
void register_calibrate(CLI::App& app, int& exit_code);
void register_figures(CLI::App& app, int& exit_code);
void register_plan(CLI::App& app, int& exit_code);
void register_fit(CLI::App& app, int& exit_code);
void register_predict(CLI::App& app, int& exit_code);
void register_evaluate(CLI::App& app, int& exit_code);
void register_preview(CLI::App& app, int& exit_code);
void register_character(CLI::App& app, int& exit_code);
void register_animate(CLI::App& app, int& exit_code);
void register_step(CLI::App& app, int& exit_code);
void register_demo(CLI::App& app, int& exit_code);

}  // namespace holostep::cli
