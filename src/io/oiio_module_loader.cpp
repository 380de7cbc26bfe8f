// A shared build's OpenImageIO writer: the module phongrast_modules/phongrast_oiio.so
// in the directory of the library this file is part of (libphongrast_io),
// opened the first time a format other than PNG is written
// (oiio_file_writer.h says why). It stays loaded until the process ends.
#include "io/oiio_file_writer.h"

#include "phongrast/error.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <string>

namespace phongrast {
namespace {

// Where the module lies: phongrast_modules/ beside this library (the build tree and
// an installed prefix have the same layout).
std::string modulePath()
{
    Dl_info self{};
    if (!dladdr(reinterpret_cast<const void*>(&modulePath), &self) || !self.dli_fname)
        return "phongrast_modules/phongrast_oiio.so";
    const std::filesystem::path library = std::filesystem::weakly_canonical(self.dli_fname);
    return (library.parent_path() / "phongrast_modules" / "phongrast_oiio.so").string();
}

struct LoadedModule {
    const OiioFileWriter* writer = nullptr;
    std::string error; // why it is missing
};

LoadedModule load()
{
    const std::string path = modulePath();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) return {nullptr, "cannot load " + path + " (" + dlerror() + ")"};
    using Entry = const OiioFileWriter* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, "phongrast_oiio_file_writer_v1"));
    if (!entry) return {nullptr, path + " is not this version's OpenImageIO module (" + dlerror() + ")"};
    return {entry(), ""};
}

} // namespace

const OiioFileWriter& oiioFileWriter(const std::string& forPath)
{
    static std::once_flag once;
    static LoadedModule module;
    std::call_once(once, [] { module = load(); });
    if (!module.writer)
        throw Error(forPath + ": this format is written through OpenImageIO, and " + module.error +
                    "; .png needs no module");
    return *module.writer;
}

} // namespace phongrast
