#include "embree/embree_device.hpp"

#include <utility>

#include "core/error.hpp"

namespace parallax {

EmbreeDevice::EmbreeDevice(std::string who) : who_(std::move(who)) {
    device_ = rtcNewDevice(nullptr);
    if (device_ == nullptr) {
        throw Error(who_ + ": Embree could not create a device (error code " +
                    std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    }
    rtcSetDeviceErrorFunction(device_, on_error, this);
    rtcSetDeviceMemoryMonitorFunction(device_, on_memory, this);
}

EmbreeDevice::~EmbreeDevice() {
    rtcReleaseDevice(device_);
}

void EmbreeDevice::on_error(void* self, RTCError code, const char* message) {
    auto* device = static_cast<EmbreeDevice*>(self);
    const std::lock_guard<std::mutex> lock(device->mutex_);
    device->last_error_ = message != nullptr ? message : "error code " + std::to_string(int(code));
}

bool EmbreeDevice::on_memory(void* self, ssize_t bytes, bool /*post*/) {
    static_cast<EmbreeDevice*>(self)->embree_bytes_ += std::int64_t(bytes);
    return true;  // never refuse an allocation: a failed one is an Embree error, reported
}

void EmbreeDevice::check(const char* what) const {
    const RTCError code = rtcGetDeviceError(device_);
    if (code != RTC_ERROR_NONE) {
        const std::lock_guard<std::mutex> lock(mutex_);
        throw Error(
            who_ + ": Embree failed to " + what + ": " +
            (last_error_.empty() ? "error code " + std::to_string(int(code)) : last_error_));
    }
}

}  // namespace parallax
