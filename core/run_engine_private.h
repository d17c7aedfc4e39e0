#pragma once
// The run engine's private pieces shared by its two source files
// (run_engine.cpp: the run's sequence; run_engine_steps.cpp: the states'
// building blocks). Not installed: include only from core/.

#include "imualign/core/run_engine.h"

#include <string>

namespace imualign {

// Ends the run: the table or the store failed (Faulted).
struct RunEngine::Fault {
    FailureCode code;
    std::string message;
};
// Ends the run: an abort was requested (operator, signal) or no unit is left.
struct RunEngine::Aborted {
    FailureCode code;
    std::string message;
};

template <class F>
void RunEngine::record(F &&f)
{
    try {
        f();
    } catch (const std::exception &e) {
        throw Fault{FailureCode::Database, std::string("results store: ") + e.what()};
    }
}

}  // namespace imualign
