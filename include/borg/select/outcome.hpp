// borg/select/outcome.hpp - what a selector learns from one run of an implementation.
#pragma once

#include "borg/time.hpp"

namespace borg::select {

/// A run that finished without the failed flag is a success; one stopped
/// with the failed flag is a failure; one stopped by its parent before
/// either teaches nothing and is not reported.
struct outcome {
    bool success = false;
    seconds duration = 0;  // from start to finish or stop
};

}  // namespace borg::select
