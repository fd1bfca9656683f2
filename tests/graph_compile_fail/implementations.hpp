// The implementations every case shares; each case adds the rest.
#pragma once

#include "behaviors.hpp"

#include <borg/executive.hpp>

struct gcf::leaf_1 {};
