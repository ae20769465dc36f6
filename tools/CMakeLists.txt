# Each sub-folder with a CMakeLists.txt is one library or program.
hallux_add_component_dirs()
