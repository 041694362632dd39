// Placeholder until the generator lands (replaced by the compile command).
#include "cli/Commands.h"
namespace footmbs::cli {
void addCompileCommand(CLI::App& app, int& status) { (void)app; (void)status; }
}
