#!/usr/bin/env bash
# Builds a ThreadSanitizer-instrumented libQt6Core from Debian's own source of the installed Qt
# (apt-get source qt6-base), for the `tsan` preset's tests: they load it instead of Debian's
# (the preset's CMAKE_BUILD_RPATH). Only Core: every hand-over between
# threads in Qt (posted events, QMutex, QWaitCondition, QSemaphore, the thread pool's queue) is
# Core's, so with Core instrumented TSan sees the ordering Qt gives Leme's threads, and the rest
# of Qt (Gui, Widgets, Qt 3D), uninstrumented, makes no accesses TSan checks (docs/design.md).
# Same source, patches and Core features as Debian's build (debian/rules), so the library is a
# drop-in for Debian's: the other Qt libraries link against its versioned symbols.
# Idempotent: does nothing when build/tsan-qt/lib/libQt6Core.so.6 is there, built with this
# script's patches (the stamp beside it; a library of older patches is rebuilt, a few steps if
# build/tsan-qt/build is still there). Needs root for the
# source list and the build dependencies. The first build is long (Core is 316 build steps,
# instrumented; over an hour on two cores shared with other builds).
# scripts/common.sh runs it for LEME_PRESET=tsan; tests/tsan/qt_handover.cpp checks that the
# library loaded is this one (Debian's makes its "ordered" run fail).
source "$(dirname "$0")/common.sh"

TSAN_QT_DIR="$LEME_ROOT/build/tsan-qt"
TSAN_QT_LIB="$TSAN_QT_DIR/lib/libQt6Core.so.6"
TSAN_QT_PATCHES=1  # raise when a patch below changes
TSAN_QT_STAMP="$TSAN_QT_DIR/lib/patches-$TSAN_QT_PATCHES"
[[ -f "$TSAN_QT_LIB" && -f "$TSAN_QT_STAMP" ]] && exit 0

QT_VERSION=$(dpkg-query -W -f='${Version}' libqt6core6)
echo "leme: building a ThreadSanitizer libQt6Core from Debian's qt6-base $QT_VERSION (once)"

# Debian's sources: the same archive as the packages, as deb-src.
if ! apt-get source --print-uris -qq "qt6-base=$QT_VERSION" >/dev/null 2>&1; then
  cat >/etc/apt/sources.list.d/leme-deb-src.sources <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  apt-get update -qq
fi
# What Core needs to build: the libraries Debian's libQt6Core.so.6 links, and dpkg-source.
export DEBIAN_FRONTEND=noninteractive
apt-get install -y -qq --no-install-recommends dpkg-dev libicu-dev libglib2.0-dev \
  libdouble-conversion-dev libpcre2-dev zlib1g-dev libzstd-dev libb2-dev >/dev/null

mkdir -p "$TSAN_QT_DIR/src"
cd "$TSAN_QT_DIR/src"
SOURCE_DIR=$(find . -maxdepth 1 -type d -name 'qt6-base-*' | head -1)
if [[ -z "$SOURCE_DIR" ]]; then
  apt-get source -qq "qt6-base=$QT_VERSION"  # unpacks and applies Debian's patches
  SOURCE_DIR=$(find . -maxdepth 1 -type d -name 'qt6-base-*' | head -1)
fi
SOURCE_DIR=$(cd "$SOURCE_DIR" && pwd)

# QProcess starts a child with clone(CLONE_VM | CLONE_VFORK), which TSan does not intercept: the
# child then runs Core's instrumented code in the parent's memory, TSan's state included, until
# it execs. TSan's state was corrupted that way (races reported in Leme's locked queue, "starting
# new threads after multi-threaded fork" in test_remote_server's openssl). Under TSan, QProcess
# takes the fork() path Qt itself uses where pidfds are missing (QTBUG-86285), which TSan handles.
QPROCESS_UNIX="$SOURCE_DIR/src/corelib/io/qprocess_unix.cpp"
if ! grep -q 'leme: fork under TSan' "$QPROCESS_UNIX"; then
  sed -i 's|^    int ffdflags = FFD_CLOEXEC;$|&\n#if defined(__SANITIZE_THREAD__)  // leme: fork under TSan (scripts/tsan-qt.sh)\n    ffdflags \|= FFD_USE_FORK;\n#endif|' "$QPROCESS_UNIX"
  grep -q 'leme: fork under TSan' "$QPROCESS_UNIX" || { echo "leme: cannot patch $QPROCESS_UNIX"; exit 1; }
fi

# Core's features and install paths as debian/rules sets them (QLibraryInfo's paths, where Qt
# looks for its plugins, are built into Core); every other module off (Core does not depend on
# them). -O1 keeps TSan's stacks readable; -g1 gives them lines.
MULTIARCH=$(dpkg-architecture -qDEB_HOST_MULTIARCH)
cmake -S "$SOURCE_DIR" -B "$TSAN_QT_DIR/build" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS="-fsanitize=thread -O1 -g1" \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread -O1 -g1" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" \
  -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DBUILD_EXAMPLES=OFF -DQT_BUILD_EXAMPLES=OFF -DQT_BUILD_TESTS=OFF \
  -DCMAKE_INSTALL_PREFIX=/usr -DINSTALL_BINDIR=lib/qt6/bin -DINSTALL_LIBDIR="lib/$MULTIARCH" \
  -DINSTALL_LIBEXECDIR=lib/qt6/libexec -DINSTALL_ARCHDATADIR="lib/$MULTIARCH/qt6" \
  -DINSTALL_DATADIR=share/qt6 -DINSTALL_HOSTDATADIR="lib/$MULTIARCH/qt6" \
  -DINSTALL_DOCDIR=share/qt6/doc -DINSTALL_SYSCONFDIR=/etc/xdg \
  -DINSTALL_INCLUDEDIR="include/$MULTIARCH/qt6" -DINSTALL_PLUGINDIR="lib/$MULTIARCH/qt6/plugins" \
  -DINSTALL_TRANSLATIONDIR=share/qt6/translations -DINSTALL_MKSPECSDIR="lib/$MULTIARCH/qt6/mkspecs" \
  -DINSTALL_EXAMPLESDIR="lib/$MULTIARCH/qt6/examples" -DINSTALL_PUBLICBINDIR=bin \
  -DFEATURE_gui=OFF -DFEATURE_widgets=OFF -DFEATURE_network=OFF -DFEATURE_sql=OFF \
  -DFEATURE_dbus=OFF -DFEATURE_testlib=OFF -DFEATURE_xml=OFF -DFEATURE_printsupport=OFF \
  -DFEATURE_concurrent=OFF \
  -DFEATURE_mimetype_database=OFF -DFEATURE_doubleconversion=ON -DFEATURE_glib=ON \
  -DFEATURE_icu=ON -DFEATURE_pcre2=ON -DFEATURE_system_pcre2=ON -DFEATURE_zlib=ON \
  -DFEATURE_system_libb2=ON -DFEATURE_rpath=OFF -DFEATURE_relocatable=OFF
cmake --build "$TSAN_QT_DIR/build" --target Core

mkdir -p "$TSAN_QT_DIR/lib"
cp -L "$TSAN_QT_DIR/build/lib/$MULTIARCH/libQt6Core.so.6" "$TSAN_QT_LIB.tmp"
mv "$TSAN_QT_LIB.tmp" "$TSAN_QT_LIB"  # whole or absent: the check at the top relies on it
rm -f "$TSAN_QT_DIR"/lib/patches-*
touch "$TSAN_QT_STAMP"
echo "leme: $TSAN_QT_LIB"
