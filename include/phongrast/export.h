// PHONGRAST_API marks what the library exports. The library is compiled with
// hidden symbols by default (-fvisibility=hidden), so a shared build exports
// exactly the declarations that carry this macro: the public API, and nothing
// of the internals an application could come to depend on. In a static build
// the attribute changes nothing. C and C++ alike.
#ifndef PHONGRAST_EXPORT_H
#define PHONGRAST_EXPORT_H

#if defined(__GNUC__) || defined(__clang__)
#define PHONGRAST_API __attribute__((visibility("default")))
#else
#define PHONGRAST_API
#endif

#endif
