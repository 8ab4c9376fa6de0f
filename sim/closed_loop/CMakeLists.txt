# sim/closed_loop: what a closed-loop imitation flight needs from the simulator: the M100 model behind
# the simulated flight controller, the new scene, the flown track and its ground truth, the
# simulated detector. Host only. See README.md.
add_library(imitfilm_sim_closed_loop STATIC drone_vehicle.cpp imitation_scene.cpp flown_track.cpp sim_detector.cpp)
imitfilm_host_code(imitfilm_sim_closed_loop)
target_link_libraries(imitfilm_sim_closed_loop PUBLIC imitfilm_sim_drone imitfilm_sim_fc imitfilm_sim_groundtruth
                      imitfilm_sim_trajectories imitfilm_sim_world imitfilm_sim_geometry)
imitfilm_cli_link(imitfilm_sim_closed_loop)
