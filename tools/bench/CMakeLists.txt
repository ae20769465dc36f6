# Benchmarks: each prints figures and asserts nothing (the tests never time).
hallux_add_component_dirs()
