#pragma once
// The filming mission of the board binary (tools/flight/mission.cpp).

namespace imitfilm::flight {

// `imitfilm-flight --board NAME --style FILE ...`; argv[0] is the program name.
int run_mission(int argc, char** argv);
// Registers the film app (for `imitfilm-flight replay` of a mission's log).
void register_film_app_for_replay();

}  // namespace imitfilm::flight
