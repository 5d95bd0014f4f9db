tuner_add_plugin(mpso mpso.cpp mpso_plugin.cpp)
