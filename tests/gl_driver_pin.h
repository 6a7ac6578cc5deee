#pragma once
// Keeps the OpenGL driver's libraries loaded to the end of a sanitizer build's test program
// (issue 21), so that LeakSanitizer can name them.
//
// LeakSanitizer reports at exit, after QGuiApplication is gone. By then Mesa has dlclose()d its
// driver (swrast_dri.so under LIBGL_ALWAYS_SOFTWARE, libGLX_mesa through libglvnd) when the X
// connection closed, so the frames of what the driver allocated and kept print as
// `<unknown module>`, which no `leak:` suppression can match. Called once a GL context has been
// made (the driver is loaded then), pinGlDriverLibraries() reopens each of those libraries with
// RTLD_NOLOAD | RTLD_NODELETE: nothing new is loaded, and the loaded ones are never unloaded, so
// their frames keep the library's name and tests/lsan.supp can name the library. Only in a
// sanitizer build; the ordinary build unloads the driver as before.

#include "tests/sanitizer_build.h"

#if LEME_SANITIZER_BUILD
#include <dlfcn.h>
#include <link.h>

#include <cstring>
#include <string>
#include <vector>
#endif

namespace leme::test {

inline void pinGlDriverLibraries() {
#if LEME_SANITIZER_BUILD
    std::vector<std::string> names;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) -> int {
            const char* name = info->dlpi_name;
            if (name && (std::strstr(name, "/dri/") || std::strstr(name, "libGLX_mesa") ||
                         std::strstr(name, "libEGL_mesa") || std::strstr(name, "libgallium")))
                static_cast<std::vector<std::string>*>(data)->emplace_back(name);
            return 0;
        },
        &names);
    // Outside dl_iterate_phdr, which holds the loader's lock. The handles are never closed.
    for (const std::string& name : names)
        dlopen(name.c_str(), RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

}  // namespace leme::test
