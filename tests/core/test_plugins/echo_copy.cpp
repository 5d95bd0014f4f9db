// The same kind and name as echo_controller.cpp, in another folder: a duplicate.
#define ECHO_PLUGIN_VERSION "2.0.0"
#include "echo_controller.cpp"
