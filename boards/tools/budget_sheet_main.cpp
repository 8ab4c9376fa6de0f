// imitfilm-budget-sheet: the budget sheet of every board (boards/tools/budget_cli.cpp).
#include "boards/tools/budget_cli.hpp"

int main(int argc, char** argv) { return imitfilm::boards::run_budget_sheet(argc, argv); }
