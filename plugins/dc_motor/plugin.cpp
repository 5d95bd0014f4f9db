// The plugin entry point of the dc-motor plant; the plant itself is in dc_motor.hpp/.cpp.
#include "tuner/plugin.hpp"

#include "dc_motor.hpp"

TUNER_PLUGIN(tuner::PluginKind::plant, "dc-motor", "1.0.0",
             "a DC motor position servo: shaft angle, speed and armature current (3 states)",
             tuner::dc_motor::DcMotorFactory)
