// One Embree 3 device with its errors turned into parallax::Error, shared by the ground truth
// (src/truth/embree_bvh) and the bakers (src/bake/vdm_bake_mesh). Embree reports errors through
// a callback and a per-thread error code; the callback keeps the message of the failing call
// (under a lock: a bake builds BVHs on many threads), and check() turns the code and the message
// into an Error that names who failed at what.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>

#include <embree3/rtcore.h>

namespace parallax {

class EmbreeDevice {
  public:
    // `who` starts every error message ("truth", "vdm bake"). Throws parallax::Error when
    // Embree cannot create a device.
    explicit EmbreeDevice(std::string who);
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }
    // Throws parallax::Error if the device recorded an error on this thread since the last
    // check: "<who>: Embree failed to <what>: <Embree's message>".
    void check(const char* what) const;
    // What Embree has allocated (BVH nodes and leaves, in blocks it reserves ahead: an upper
    // bound of what is resident), bytes.
    std::int64_t memory_bytes() const { return embree_bytes_.load(); }

  private:
    static void on_error(void* self, RTCError code, const char* message);
    static bool on_memory(void* self, ssize_t bytes, bool post);

    std::string who_;
    RTCDevice device_ = nullptr;
    mutable std::mutex mutex_;  // guards last_error_
    std::string last_error_;
    std::atomic<std::int64_t> embree_bytes_{0};
};

}  // namespace parallax
