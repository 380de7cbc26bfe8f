// The C API's errors: exceptions become codes here and nowhere else, with the
// thread's last message and the process-wide callback.
#include "capi/capi_internal.h"

#include "phongrast/error.h"

#include <mutex>
#include <new>
#include <string>

namespace phongrast::capi {
namespace {

// The last failed call's message, per thread. When even storing it fails (no
// memory for the string), `fallback` stands in for it.
thread_local std::string lastMessage;
thread_local const char* fallback = nullptr;

// The callback and its user pointer change together, under the mutex; a
// failure takes a copy and calls it outside, so that a callback may itself
// call phongrast (and fail) without deadlocking.
std::mutex callbackMutex;
phongrast_error_callback callback = nullptr;
void* callbackUser = nullptr;

phongrast_error fail(phongrast_error code, const char* function, const char* what) noexcept
{
    const char* message = "out of memory while reporting an error";
    try {
        lastMessage.assign(function).append(": ").append(what);
        fallback = nullptr;
        message = lastMessage.c_str();
    } catch (...) {
        fallback = message;
    }
    phongrast_error_callback cb;
    void* user;
    {
        std::lock_guard<std::mutex> lock(callbackMutex);
        cb = callback;
        user = callbackUser;
    }
    if (cb) {
        // A copy, so that the callback's own failing calls (which overwrite
        // lastMessage) do not pull the message from under it.
        std::string copy;
        const char* passed = "out of memory while reporting an error";
        try {
            copy = message;
            passed = copy.c_str();
        } catch (...) {
        }
        cb(user, code, passed);
    }
    return code;
}

} // namespace

ArgumentError::~ArgumentError() = default;

phongrast_error runGuarded(const char* function, void (*body)(void*), void* context) noexcept
{
    try {
        body(context);
        return PHONGRAST_OK;
    } catch (const ArgumentError& e) {
        return fail(PHONGRAST_ERROR_INVALID_ARGUMENT, function, e.what());
    } catch (const Error& e) {
        return fail(PHONGRAST_ERROR_INVALID_INPUT, function, e.what());
    } catch (const std::bad_alloc&) {
        return fail(PHONGRAST_ERROR_OUT_OF_MEMORY, function, "out of memory");
    } catch (const std::exception& e) {
        return fail(PHONGRAST_ERROR_UNKNOWN, function, e.what());
    } catch (...) {
        return fail(PHONGRAST_ERROR_UNKNOWN, function, "an exception that is not a std::exception");
    }
}

} // namespace phongrast::capi

extern "C" {

const char* phongrast_error_name(phongrast_error code) noexcept
{
    switch (code) {
    case PHONGRAST_OK: return "PHONGRAST_OK";
    case PHONGRAST_ERROR_INVALID_ARGUMENT: return "PHONGRAST_ERROR_INVALID_ARGUMENT";
    case PHONGRAST_ERROR_INVALID_INPUT: return "PHONGRAST_ERROR_INVALID_INPUT";
    case PHONGRAST_ERROR_OUT_OF_MEMORY: return "PHONGRAST_ERROR_OUT_OF_MEMORY";
    case PHONGRAST_ERROR_UNKNOWN: return "PHONGRAST_ERROR_UNKNOWN";
    }
    return "(not a phongrast_error)";
}

const char* phongrast_last_error_message(void) noexcept
{
    using namespace phongrast::capi;
    return fallback ? fallback : lastMessage.c_str();
}

void phongrast_set_error_callback(phongrast_error_callback cb, void* user) noexcept
{
    using namespace phongrast::capi;
    std::lock_guard<std::mutex> lock(callbackMutex);
    callback = cb;
    callbackUser = user;
}

} // extern "C"
