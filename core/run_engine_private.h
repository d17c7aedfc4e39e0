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

// A thermal run's plan against the station and the engine (run_engine_thermal.cpp):
// throws PreconditionError naming every problem (no chamber, a set point
// outside the chamber's range, a ramp beyond its maximum, a bad soak rule, too
// few fitted set points for the model order, a bad reference). Nothing for a
// profile without a thermal plan.
void validateThermalRun(const RunSetup &setup, bool has_chamber);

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
