#pragma once
// Constants shared by the simulated controller and the tests (like libmodbus'
// unit-test.h): identity values and the fault-injection registers. These
// registers are the simulator's own, outside any controller's register map:
// holding registers at kFaultBase.. (global, not per axis).

#include <cstdint>
#include <string>

namespace imualign::devices::sim {

inline constexpr std::uint16_t kModelId = 0x1A75;     // what model_id reads on the simulator
inline constexpr std::uint16_t kFirmwareVersion = 0x0103;

inline constexpr int kFaultBase = 900;
enum FaultRegister : int {
    kFaultReplyDelayMs = kFaultBase + 0,  // every reply is delayed this long (0 = off)
    kFaultDropReplies = kFaultBase + 1,   // the next N requests get no reply; 65535 = all until cleared
    kFaultExceptionCode = kFaultBase + 2, // reply to the next kFaultExceptionCount requests with this exception
    kFaultExceptionCount = kFaultBase + 3,// (65535 = all until cleared)
    kFaultEStop = kFaultBase + 4,         // 1 = e-stop button pressed, 0 = released
    kFaultDoorOpen = kFaultBase + 5,      // 1 = door open (interlock)
    kFaultStallAxis = kFaultBase + 6,     // 1 + axis = that axis stalls, 0 = none
    kFaultDriveFault = kFaultBase + 7,    // write 1 + axis: drive fault on that axis now
    // Not a fault: how the simulated operator mounted the fixture (the IMU
    // simulator reads it). 0 = as started, 1..6 = +x, -x, +y, -y, +z, -z up.
    kSimMount = kFaultBase + 8,
    kFaultEnd = kFaultBase + 9,
};

inline constexpr const char *kMountAxes[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
// 1..6 for "+x" .. "-z"; 0 for anything else.
inline std::uint16_t mountCode(const std::string &axis)
{
    for (std::uint16_t k = 0; k < 6; ++k)
        if (axis == kMountAxes[k])
            return std::uint16_t(k + 1);
    return 0;
}

}  // namespace imualign::devices::sim
