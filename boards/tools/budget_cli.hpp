#pragma once
// The budget sheet as a command (boards/tools/budget_cli.cpp): argv[0] is the command's name.

namespace imitfilm::boards {
int run_budget_sheet(int argc, char** argv);
}  // namespace imitfilm::boards
