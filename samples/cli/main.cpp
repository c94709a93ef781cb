// `holostep`: git-style front end over the analysis and runtime libraries.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "samples/cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"HoloStep: stepping analysis and animation"};
  app.require_subcommand(1);
  int exit_code = 0;
  holostep::cli::register_inspect(app, exit_code);
  holostep::cli::register_convert(app, exit_code);
  holostep::cli::register_analyze(app, exit_code);
  holostep::cli::register_calibrate(app, exit_code);
  holostep::cli::register_synth(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "holostep: " << e.what() << "\n";
    return 2;
  }
  return exit_code;
}
