// Makes borg-gen run for the compile-fail cases, and checks the header alone compiles.
#include "behaviors.hpp"
