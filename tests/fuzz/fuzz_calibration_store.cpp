// The calibration store (app/station/calibration_store.cpp): a frame-correction file with any
// content loads as a unit quaternion or throws std::runtime_error; a loaded one saves and loads
// back to the same rotation.
#include <cmath>

#include "app/station/calibration_store.hpp"
#include "fuzz_file_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const std::filesystem::path p = ns::fuzz::writeInput("frame.mocap-alignment.yaml", data, size);
    std::optional<ns::Quat> q;
    try {
        q = ns::station::loadFrameCorrection(p);
    } catch (const std::runtime_error& e) {
        ns::fuzz::require(e.what() != nullptr);
        return 0;
    }
    ns::fuzz::require(q.has_value());  // the file exists
    ns::fuzz::require(std::isfinite(q->norm()) && std::abs(q->norm() - 1.0f) < 1e-3f);
    const std::filesystem::path back = ns::fuzz::scratchDir() / "back.yaml";
    ns::station::saveFrameCorrection(back, *q);
    const std::optional<ns::Quat> again = ns::station::loadFrameCorrection(back);
    ns::fuzz::require(again.has_value() && std::abs(std::abs(again->dot(*q)) - 1.0f) < 1e-4f);
    return 0;
}
