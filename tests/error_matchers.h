// Checking what an Error says: the loaders and validators promise messages
// that name the file and the line or byte offset of the problem.
#pragma once

#include "phongrast/error.h"

#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <string>

namespace phongrast::testing {

// The message of the Error that f throws ("" and a failure if none).
inline std::string errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw a non-phongrast exception: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no Error thrown";
    return {};
}

// Success when message contains every one of parts.
inline ::testing::AssertionResult mentions(const std::string& message, std::initializer_list<std::string> parts)
{
    for (const std::string& p : parts)
        if (message.find(p) == std::string::npos)
            return ::testing::AssertionFailure() << "message \"" << message << "\" lacks \"" << p << "\"";
    return ::testing::AssertionSuccess();
}

} // namespace phongrast::testing
