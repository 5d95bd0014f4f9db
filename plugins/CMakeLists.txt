# Every sub-folder with a CMakeLists.txt is one plugin (built with tuner_add_plugin).
tuner_add_subfolders()
