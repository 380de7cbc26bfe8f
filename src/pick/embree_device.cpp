#include "pick/embree_device.h"

#include "phongrast/error.h"
#include "phongrast/render.h"

#include <initializer_list>

namespace phongrast {

const char* embreeErrorName(RTCError code)
{
    switch (code) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
    }
    return "unknown Embree error code";
}

EmbreeDevice::EmbreeDevice()
{
    // Debian's Embree uses oneTBB for its builds, so a commit issued inside a
    // tbb::task_arena uses that arena's threads. Its kernels are capped at the
    // machine's instruction set (PHONGRAST_ISA), which also caps the native
    // packet width.
    const char* config = "max_isa=avx512";
    switch (machineIsa()) {
    case Isa::Scalar: config = "max_isa=sse2"; break;
    case Isa::Sse4: config = "max_isa=sse4.2"; break;
    case Isa::Avx2: config = "max_isa=avx2"; break;
    default: break;
    }
    device_ = rtcNewDevice(config);
    if (!device_) {
        const RTCError code = rtcGetDeviceError(nullptr);
        throw Error(std::string("embree: cannot create a device: ") + embreeErrorName(code));
    }
    rtcSetDeviceErrorFunction(device_, &EmbreeDevice::onError, this);
}

EmbreeDevice::~EmbreeDevice()
{
    if (device_) rtcReleaseDevice(device_);
}

void EmbreeDevice::onError(void* self, RTCError code, const char* message) noexcept
{
    // Runs inside Embree: record, never throw.
    try {
        auto* d = static_cast<EmbreeDevice*>(self);
        std::lock_guard<std::mutex> lock(d->mutex_);
        if (d->firstCode_ == RTC_ERROR_NONE) {
            d->firstCode_ = code;
            d->firstMessage_ = message ? message : "";
        }
    } catch (...) {
        // Out of memory while copying the message: the code is still checked.
    }
}

void EmbreeDevice::check(const char* what)
{
    const RTCError threadCode = rtcGetDeviceError(device_); // also clears it
    RTCError code;
    std::string message;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        code = firstCode_;
        message = std::move(firstMessage_);
        firstCode_ = RTC_ERROR_NONE;
        firstMessage_.clear();
    }
    if (code == RTC_ERROR_NONE) code = threadCode;
    if (code == RTC_ERROR_NONE) return;
    std::string text = std::string("embree: ") + what + ": " + embreeErrorName(code);
    if (!message.empty()) text += ": " + message;
    throw Error(text);
}

bool EmbreeDevice::nativePacketWidth(int width) const
{
    switch (width) {
    case 4: return rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED) != 0;
    case 8: return rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED) != 0;
    case 16: return rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED) != 0;
    default: return false;
    }
}

bool EmbreeDevice::supportsPacketWidth(int width) const
{
    // A packet wider than the CPU's runs emulated (Embree splits it), with
    // the same hits: only its callbacks would see other packet sizes, and the
    // picker registers none. Packets of any size need Embree built with them,
    // which a native 4-wide packet shows.
    switch (width) {
    case 1: return true;
    case 4:
    case 8:
    case 16: return nativePacketWidth(4);
    default: return false;
    }
}

int EmbreeDevice::nativePacketWidth() const
{
    for (int w : {16, 8, 4})
        if (nativePacketWidth(w)) return w;
    return 1;
}

} // namespace phongrast
