// footmbs: anatomy compiler and cross-engine verifier for multibody foot models.
#include <iostream>

#include "cli/Commands.h"
#include "generator/common/InputError.h"

namespace footmbs::cli {

int guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const CliExit& e) {
    return e.status;
  } catch (const std::exception& e) {
    std::cerr << "footmbs: internal error: " << e.what() << "\n";
    return 3;
  }
}

}  // namespace footmbs::cli

int main(int argc, char** argv) {
  CLI::App app{"footmbs: compile anatomical foot models and cross-check them in two dynamics engines"};
  app.require_subcommand(1);
  int status = 0;
  footmbs::cli::addCompileCommand(app, status);
  footmbs::cli::addLoadsCommand(app, status);
  footmbs::cli::addDiffCommand(app, status);
  footmbs::cli::addLintCommand(app, status);
  footmbs::cli::addVerifyCommand(app, status);
  footmbs::cli::addReportCommand(app, status);
  footmbs::cli::addDynamicsCommand(app, status);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Usage mistakes are bad input too: exit 2 (CLI11 would exit 106 etc.), but --help
    // is a success.
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return status;
}
