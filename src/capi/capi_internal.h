// The C API's insides (phongrast/phongrast_c.h): the handles that both the
// renderer's part (src/capi) and the picker's part (src/pick/capi_picker.cpp)
// see, the one place where exceptions become error codes, and the checks of
// arguments that only C can get wrong (NULL, enum values, counts).
#pragma once

#include "phongrast/export.h"
#include "phongrast/phongrast_c.h"
#include "phongrast/prepared_scene.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstring>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

struct phongrast_mesh {
    phongrast_scene* scene = nullptr;
    phongrast::MeshId id = 0;
    bool removed = false; // set by phongrast_scene_remove_mesh; the handle then only answers errors
};

struct phongrast_scene {
    phongrast::PreparedScene prepared;
    // Every mesh handle given out, live or removed: a removed mesh's handle
    // stays allocated until the scene goes, so that a call on it is an error
    // rather than a use after free (MeshIds are never reused, so it cannot
    // come to name another mesh either).
    std::vector<std::unique_ptr<phongrast_mesh>> handles;
    std::unordered_map<phongrast::MeshId, phongrast_mesh*> live;
    // What loading it warned about (phongrast::describe of each LoadWarning).
    std::vector<std::string> loadWarnings;

    // A handle for a mesh just added to the scene (or loaded with it).
    // Handles are made eagerly, so that finding one (handleOf) only reads
    // and may run concurrently with other reads of the scene.
    phongrast_mesh* addHandle(phongrast::MeshId id);
    phongrast_mesh* handleOf(phongrast::MeshId id) const;
};

namespace phongrast::capi {

// A mistake of the calling code (PHONGRAST_ERROR_INVALID_ARGUMENT), as
// distinct from malformed input (phongrast::Error). Exported, like
// runGuarded, only because the pick library throws it into the core
// library's handler; neither is part of the API.
class PHONGRAST_API ArgumentError : public std::runtime_error {
public:
    explicit ArgumentError(const std::string& what) : std::runtime_error(what) {}
    ~ArgumentError() override; // out of line: one typeinfo, in the core library
};

// Runs body(context) and turns whatever it throws into a code: the message
// ("function: what") becomes this thread's last error message and goes to the
// error callback. The single handler of both libraries' C functions, so that
// they share one thread-local message and one callback.
PHONGRAST_API phongrast_error runGuarded(const char* function, void (*body)(void*), void* context) noexcept;

// The same for a lambda: `return guarded(__func__, [&] { ... });`.
template <class F> phongrast_error guarded(const char* function, F&& f) noexcept
{
    using Fn = std::remove_reference_t<F>;
    return runGuarded(function, [](void* c) { (*static_cast<Fn*>(c))(); }, static_cast<void*>(&f));
}

// An ArgumentError naming the parameter when p is NULL.
inline void notNull(const void* p, const char* name)
{
    if (!p) throw ArgumentError(std::string(name) + " is NULL");
}
// *p, or an ArgumentError naming the parameter.
template <class T> T& deref(T* p, const char* name)
{
    notNull(p, name);
    return *p;
}

// The scene of a live mesh handle.
inline phongrast_scene& sceneOf(const phongrast_mesh* mesh)
{
    const phongrast_mesh& m = deref(mesh, "mesh");
    if (m.removed)
        throw ArgumentError("mesh (id " + std::to_string(m.id) + ") was removed from its scene");
    return *m.scene;
}

// An enum value known to lie in [0, last], or an ArgumentError naming the
// parameter, its value and its type. C can pass any int where an enum is
// declared; the C++ enums have the same values. (The C enums have no fixed
// underlying type, so C++ may treat a value beyond their bits as undefined;
// GCC and Clang keep the value unless built with -fstrict-enums, which this
// code must not be.) The value is read as the int C stored, never loaded as
// the enum: that load is what is undefined (UBSan's -fsanitize=enum).
template <class To, class From> To checkedEnum(const From& value, From last, const char* name, const char* type)
{
    static_assert(sizeof(From) == sizeof(int), "C enums are ints here");
    int stored;
    std::memcpy(&stored, &value, sizeof stored);
    const long long v = stored; // as C passed it: -1, not 4294967295
    if (v < 0 || v > static_cast<long long>(last))
        throw ArgumentError(std::string(name) + " " + std::to_string(v) + " is not a " + type);
    return static_cast<To>(v);
}

// count elements at p (which may be NULL only when count is 0), or an
// ArgumentError naming the parameter.
inline void checkArray(const void* p, std::size_t count, std::size_t elementBytes, const char* name)
{
    if (count > std::size_t(std::numeric_limits<std::ptrdiff_t>::max()) / elementBytes)
        throw ArgumentError(std::string(name) + ": " + std::to_string(count) + " elements are more than memory can hold");
    if (count > 0 && !p) throw ArgumentError(std::string(name) + " is NULL for " + std::to_string(count) + " elements");
}
template <class T> std::span<const T> arrayOf(const T* p, std::size_t count, const char* name)
{
    checkArray(p, count, sizeof(T), name);
    return {p, count};
}

// count vec3s from 3 * count floats at xyz (which may be NULL only when count
// is 0); ArgumentError when 3 * count floats cannot be an array.
inline std::vector<glm::vec3> vec3s(const float* xyz, std::size_t count, const char* name)
{
    checkArray(xyz, count, 3 * sizeof(float), name);
    std::vector<glm::vec3> out(count);
    for (std::size_t i = 0; i < count; ++i) out[i] = glm::vec3(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    return out;
}

inline glm::vec3 vec3(const float v[3]) { return {v[0], v[1], v[2]}; }
inline void store(float out[3], const glm::vec3& v)
{
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

// Column-major 16 floats, element (row r, column c) at [4 c + r], as GLM
// stores a mat4 (m[c][r]).
inline glm::mat4 mat4(const float m[16])
{
    glm::mat4 out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[c][r] = m[4 * c + r];
    return out;
}
inline void store(float out[16], const glm::mat4& m)
{
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[4 * c + r] = m[c][r];
}

// phongrast_camera <-> Camera (capi_scene.cpp). storeCamera writes every
// field, the matrices' too (identity when the camera has none).
Camera toCamera(const phongrast_camera& c);
void storeCamera(phongrast_camera* out, const Camera& c);

// A handle for *out, set to NULL first so that a failed create leaves NULL.
template <class T> T*& clearedOut(T** out, const char* name)
{
    T*& o = deref(out, name);
    o = nullptr;
    return o;
}

} // namespace phongrast::capi
