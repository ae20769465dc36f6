# The walk's plumbing: the in-process runner, its match with the three
# processes, falls.  They start real processes (tools/hallux, private network namespace).
hallux_gtest(walk_run_tests SOURCES runner_test.cpp lockstep_match_test.cpp fall_test.cpp slide_watch_test.cpp realtime_test.cpp
             lifecycle_test.cpp LIBS hallux_walk_run LABELS "walk_run;integration")
add_dependencies(walk_run_tests hallux-plant hallux-planner hallux-controller hallux-log-summary hallux-logger)
# The paper's full walk, both models (about 35 s); its stance, 0.7 m steps, push recovery.
hallux_gtest(walk_full_tests SOURCES full_walk_test.cpp repeatable_walk_test.cpp LIBS hallux_walk_run LABELS walk)
hallux_gtest(walk_stance_tests SOURCES stance_test.cpp heel_load_test.cpp toe_bound_fade_test.cpp toe_off_push_test.cpp stiff_toe_stance_test.cpp long_step_test.cpp push_recovery_test.cpp step_test.cpp fast_walk_test.cpp LIBS hallux_walk_run hallux_walk_report LABELS walk)
# The plant's one-tick step against the 1/3 ms and 0.25 ms steps, both models (about a minute each).
hallux_gtest(walk_plant_step_tests SOURCES plant_step_test.cpp LIBS hallux_walk_run hallux_walk_report LABELS walk)
# The walk at the one-tick plant step with one gain, spring or time changed: 12 toe walks of about 6 s each.
hallux_gtest(walk_perturbed_tests SOURCES perturbed_walk_test.cpp LIBS hallux_walk_run LABELS walk)
add_dependencies(walk_full_tests hallux-plant hallux-planner hallux-controller hallux-logger)
# Two hosts (network namespaces joined by a veth pair), and loss at one
# receiver (nftables in the other namespace): about 45 s.
hallux_gtest(walk_network_tests SOURCES network_test.cpp LIBS hallux_walk_run LABELS "walk_run;integration")
add_dependencies(walk_network_tests hallux-plant hallux-planner hallux-controller)
