# The bounded wire check before decoding, the run id, the warning limiter.
hallux_gtest(lcmtypes_tests SOURCES wire_check_test.cpp run_follower_test.cpp LIBS hallux_lcmtypes LABELS lcmtypes)
