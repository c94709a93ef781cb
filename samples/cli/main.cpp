// `holostep`: git-style front end over the analysis and runtime libraries.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "analysis/io/batch_heap.h"
#include "samples/cli/commands.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"HoloStep: stepping analysis and animation"};
  app.require_subcommand(1);
  int exit_code = 0;
  holostep::cli::register_inspect(app, exit_code);
  holostep::cli::register_convert(app, exit_code);
  holostep::cli::register_analyze(app, exit_code);
  holostep::cli::register_calibrate(app, exit_code);
  holostep::cli::register_synth(app, exit_code);
  holostep::cli::register_figures(app, exit_code);
  holostep::cli::register_plan(app, exit_code);
  holostep::cli::register_fit(app, exit_code);
  holostep::cli::register_predict(app, exit_code);
  holostep::cli::register_evaluate(app, exit_code);
  holostep::cli::register_preview(app, exit_code);
  holostep::cli::register_character(app, exit_code);
  holostep::cli::register_animate(app, exit_code);
  holostep::cli::register_step(app, exit_code);
  holostep::cli::register_demo(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  // Libraries report errors as values; anything thrown here (allocation, CLI11 setup) still ends
  // in a message and a status, never in std::terminate.
  try {
    holostep::io::keep_freed_memory_for_reuse();
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "holostep: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "holostep: unknown error\n";
  }
  return 2;
}
