#pragma once
// An HDF5 file as Leme writes it (docs/batch.md, "HDF5 layout"): created whole, groups and
// string or number attributes by path, closed explicitly so a write error is seen. The C
// library's handles stay inside the .cpp files: users include no <hdf5.h>.
//
// Written to PATH.tmp and renamed over PATH at close() (kernel/atomic_file.h): an HDF5 file cut
// short is unreadable as a whole, so a writer killed at any point leaves the previous PATH intact
// and a reader never opens half a file (docs/design.md, "Files that survive a kill").

#include <cstdint>
#include <string>
#include <vector>

#include "kernel/result.h"

namespace leme::h5 {

class File {
  public:
    File() = default;
    ~File();
    File(const File&) = delete;
    File& operator=(const File&) = delete;

    // Starts PATH.tmp; PATH itself is untouched until close().
    Result create(const std::string& path);
    // Flushes, closes and puts the file in place; the first write error of the file's life, if
    // there was one (PATH is then left as it was). Destroyed without close(), nothing replaces
    // PATH.
    Result close();
    bool isOpen() const { return id_ >= 0; }
    const std::string& path() const { return path_; }
    std::int64_t id() const { return id_; }

    Result createGroup(const std::string& groupPath);
    // On the object at `objectPath` ("/" is the file itself).
    Result setAttribute(const std::string& objectPath, const std::string& name,
                        const std::string& value);
    Result setAttribute(const std::string& objectPath, const std::string& name,
                        const std::vector<std::string>& values);
    Result setAttribute(const std::string& objectPath, const std::string& name, double value);

  private:
    std::int64_t id_ = -1;
    std::string path_;
};

// The HDF5 library's own error stack printing is turned off once: Leme says what failed itself.
void silenceLibraryErrors();

}  // namespace leme::h5
