# planner: footsteps, CMP way-points, ICP reference, swing trajectories
# (library hallux_planner), its LCM node and the programs hallux-planner and
# hallux-send-footsteps.
add_subdirectory(core)
add_subdirectory(node)
add_subdirectory(app)
