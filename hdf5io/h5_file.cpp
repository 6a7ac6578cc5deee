#include "hdf5io/h5_file.h"

#include <hdf5.h>

#include <cstdio>
#include <type_traits>

#include "kernel/atomic_file.h"

namespace leme::h5 {

static_assert(std::is_same_v<hid_t, std::int64_t>, "HDF5 1.10 or newer: hid_t is 64-bit");

void silenceLibraryErrors() {
    static const bool once = [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)once;
}

namespace {

// A variable-length UTF-8 string type (the one h5py reads back as str).
hid_t textType() {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    return type;
}

// Replaces an attribute of that name, so writing one twice is not an error.
Result writeAttribute(hid_t file, const std::string& objectPath, const std::string& name,
                      hid_t type, hid_t space, const void* data, const std::string& where) {
    const hid_t object = H5Oopen(file, objectPath.c_str(), H5P_DEFAULT);
    if (object < 0) return Result::failure(where + ": no object " + objectPath);
    if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
    const hid_t attribute = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    // An empty array has nothing to write (and HDF5 refuses a null buffer).
    const bool empty = H5Sget_simple_extent_npoints(space) == 0;
    const bool ok = attribute >= 0 && (empty || H5Awrite(attribute, type, data) >= 0);
    if (attribute >= 0) H5Aclose(attribute);
    H5Oclose(object);
    if (!ok)
        return Result::failure(where + ": cannot write attribute " + name + " of " + objectPath);
    return Result::success();
}

}  // namespace

File::~File() {
    if (id_ < 0) return;
    H5Fclose(id_);
    std::remove(temporaryPathFor(path_).c_str());
}

Result File::create(const std::string& path) {
    silenceLibraryErrors();
    if (id_ >= 0) close();
    path_ = path;
    // Locking as usual, but not an error on a file system without it (NFS, Lustre on clusters).
    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_file_locking(access, true, true);
    id_ = H5Fcreate(temporaryPathFor(path).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
    H5Pclose(access);
    if (id_ < 0) return Result::failure(path + ": cannot create an HDF5 file");
    return Result::success();
}

Result File::close() {
    if (id_ < 0) return Result::success();
    const herr_t status = H5Fclose(id_);
    id_ = -1;
    const std::string temporary = temporaryPathFor(path_);
    if (status < 0) {
        std::remove(temporary.c_str());
        return Result::failure(path_ + ": write failed");
    }
    return commitTemporary(temporary, path_);
}

Result File::createGroup(const std::string& groupPath) {
    const hid_t group = H5Gcreate2(id_, groupPath.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (group < 0) return Result::failure(path_ + ": cannot create group " + groupPath);
    H5Gclose(group);
    return Result::success();
}

Result File::setAttribute(const std::string& objectPath, const std::string& name,
                          const std::string& value) {
    const hid_t type = textType();
    const hid_t space = H5Screate(H5S_SCALAR);
    const char* text = value.c_str();
    Result r = writeAttribute(id_, objectPath, name, type, space, &text, path_);
    H5Sclose(space);
    H5Tclose(type);
    return r;
}

Result File::setAttribute(const std::string& objectPath, const std::string& name,
                          const std::vector<std::string>& values) {
    const hid_t type = textType();
    const hsize_t count = values.size();
    const hid_t space = H5Screate_simple(1, &count, nullptr);
    std::vector<const char*> texts;
    for (const auto& v : values) texts.push_back(v.c_str());
    Result r = writeAttribute(id_, objectPath, name, type, space, texts.data(), path_);
    H5Sclose(space);
    H5Tclose(type);
    return r;
}

Result File::setAttribute(const std::string& objectPath, const std::string& name, double value) {
    const hid_t space = H5Screate(H5S_SCALAR);
    Result r = writeAttribute(id_, objectPath, name, H5T_NATIVE_DOUBLE, space, &value, path_);
    H5Sclose(space);
    return r;
}

}  // namespace leme::h5
