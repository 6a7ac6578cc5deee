#pragma once
// Replacing a whole file so that a kill or a power cut at any moment leaves either the previous
// file or the new one under its name, never a mix or half of one: the bytes go to a temporary
// beside it (same folder, so the rename stays on one file system), which is synced and renamed
// over the old name. A kill can leave the temporary behind; the next write replaces it.

#include <cstddef>
#include <string>
#include <vector>

#include "kernel/result.h"

namespace leme {

// "PATH.tmp": where a replacement of PATH is written before it is put in place.
std::string temporaryPathFor(const std::string& path);

// Whole files written atomically (temporary file, fsync unless not durable, rename).
Result writeFileAtomically(const std::string& path, const std::vector<std::byte>& bytes,
                           bool durable = true);

// For writers that fill temporaryPathFor(path) themselves (HDF5, a streamed export): syncs it
// unless not durable and renames it over `path`; removes it on failure. Errors name `path`.
Result commitTemporary(const std::string& temporary, const std::string& path, bool durable = true);

}  // namespace leme
