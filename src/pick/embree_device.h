// An Embree 3 device whose errors become phongrast::Error.
//
// Embree reports errors through a per-thread error code and an optional
// callback; exceptions must never cross its C API. So the callback only
// records the first message (it is noexcept and catches everything), and
// check() — called by our code after every Embree call that can fail, on the
// same thread — turns the recorded error into an exception on our side of the
// API.
#pragma once

#include <embree3/rtcore.h>

#include <mutex>
#include <string>

namespace phongrast {

// Name of an Embree error code ("RTC_ERROR_OUT_OF_MEMORY", ...).
const char* embreeErrorName(RTCError code);

class EmbreeDevice {
public:
    EmbreeDevice();  // throws Error when Embree cannot create a device (e.g. unsupported CPU)
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }

    // Throws Error("embree: <what>: <code>: <message>") when Embree reported
    // an error since the last check (on this thread, or through the callback
    // on any thread); the error state is cleared either way.
    void check(const char* what);

    // The widest natively supported packet size (16, 8, 4), 1 without packets.
    int nativePacketWidth() const;
    // Whether rtcIntersect<width> runs here: natively, or split by Embree.
    bool supportsPacketWidth(int width) const;

private:
    bool nativePacketWidth(int width) const;
    static void onError(void* self, RTCError code, const char* message) noexcept;

    RTCDevice device_ = nullptr;
    std::mutex mutex_;
    RTCError firstCode_ = RTC_ERROR_NONE;
    std::string firstMessage_;
};

// Owning handles: Embree objects are reference counted; these release theirs.
class EmbreeScene {
public:
    EmbreeScene() = default;
    explicit EmbreeScene(RTCScene s) : scene_(s) {}
    ~EmbreeScene() { if (scene_) rtcReleaseScene(scene_); }
    EmbreeScene(EmbreeScene&& o) noexcept : scene_(o.scene_) { o.scene_ = nullptr; }
    EmbreeScene& operator=(EmbreeScene&& o) noexcept
    {
        if (this != &o) {
            if (scene_) rtcReleaseScene(scene_);
            scene_ = o.scene_;
            o.scene_ = nullptr;
        }
        return *this;
    }
    RTCScene get() const { return scene_; }

private:
    RTCScene scene_ = nullptr;
};

class EmbreeGeometry {
public:
    EmbreeGeometry() = default;
    explicit EmbreeGeometry(RTCGeometry g) : geometry_(g) {}
    ~EmbreeGeometry() { if (geometry_) rtcReleaseGeometry(geometry_); }
    EmbreeGeometry(EmbreeGeometry&& o) noexcept : geometry_(o.geometry_) { o.geometry_ = nullptr; }
    EmbreeGeometry& operator=(EmbreeGeometry&& o) noexcept
    {
        if (this != &o) {
            if (geometry_) rtcReleaseGeometry(geometry_);
            geometry_ = o.geometry_;
            o.geometry_ = nullptr;
        }
        return *this;
    }
    RTCGeometry get() const { return geometry_; }

private:
    RTCGeometry geometry_ = nullptr;
};

} // namespace phongrast
