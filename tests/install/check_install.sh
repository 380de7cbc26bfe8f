#!/usr/bin/env bash
# The install as an embedder meets it: installs BUILD_DIR into a fresh prefix,
# checks the tree (public headers only, each compiling on its own; libraries
# with their soname when shared; the CMake package and pkg-config files), then
# builds and runs examples/embed_cpp and examples/embed_c against the prefix
# with CMake, and embed_c again through pkg-config, checks that an
# embedder's glm::vec4::r still compiles beside <phongrast/phongrast.h>, and
# configures a parent project that takes the source tree by add_subdirectory.
#
#   tests/install/check_install.sh BUILD_DIR SOURCE_DIR
#
# BUILD_DIR must have its install targets built (the libraries and the
# `phongrast` command). Works for shared and static builds (BUILD_SHARED_LIBS
# from BUILD_DIR's cache). Needs no network and no root: everything goes
# under BUILD_DIR/install-check.XXXXXX, removed on success, kept on failure.
set -euo pipefail

if [[ $# -ne 2 ]]; then
    echo "usage: $0 BUILD_DIR SOURCE_DIR" >&2
    exit 2
fi
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
[[ -f $build/CMakeCache.txt ]] || { echo "check_install: $build has no CMakeCache.txt" >&2; exit 2; }

cache() { sed -n "s/^$1:[A-Z]*=//p" "$build/CMakeCache.txt"; }
shared=$(cache BUILD_SHARED_LIBS)
libdir=$(cache CMAKE_INSTALL_LIBDIR)
generator=$(cache CMAKE_GENERATOR)
cc=$(cache CMAKE_C_COMPILER)
cxx=$(cache CMAKE_CXX_COMPILER)
version=$(sed -n 's/^#define PHONGRAST_VERSION_STRING "\(.*\)"$/\1/p' "$build/include/phongrast/version.h")
[[ -n $version ]] || { echo "check_install: no version in $build/include/phongrast/version.h" >&2; exit 2; }
case "${shared^^}" in ON | 1 | TRUE | YES | Y) shared=1 ;; *) shared=0 ;; esac
# phongrast::mpi, phongrast-mpi and mpi_render.h are installed where MPI was built.
mpi=$(cache PHONGRAST_MPI_BUILT)
case "${mpi^^}" in ON | 1 | TRUE | YES | Y) mpi=1 ;; *) mpi=0 ;; esac
mpi_includes=()
for dir in $(cache MPI_CXX_COMPILER_INCLUDE_DIRS | tr ';' ' ') $(cache MPI_CXX_ADDITIONAL_INCLUDE_DIRS | tr ';' ' '); do
    mpi_includes+=(-I"$dir")
done

work=$(mktemp -d "$build/install-check.XXXXXX")
prefix=$work/prefix
step="setting up"
trap 'status=$?; if [[ $status -ne 0 ]]; then echo "check_install: FAILED while $step; the files are in $work" >&2; else rm -rf "$work"; fi' EXIT
fail() {
    echo "check_install: $step: $*" >&2
    exit 1
}
# Runs a command with its output in a log, shown only when it fails.
logged() {
    local log=$1
    shift
    "$@" >"$log" 2>&1 || { cat "$log" >&2; fail "'$*' failed (log $log)"; }
}

step="installing $build into $prefix"
logged "$work/install.log" cmake --install "$build" --prefix "$prefix"

step="checking the installed headers"
# (phongrast/mpi_render.h belongs to phongrast::mpi: installed only with it.)
expected=$( (cd "$source/include" && ls phongrast/*.h | { if [[ $mpi == 1 ]]; then cat; else grep -vx 'phongrast/mpi_render.h'; fi; }
            echo phongrast/version.h) | sort -u)
installed=$(cd "$prefix/include" && find . -type f | sed 's|^\./||' | sort)
[[ $installed == "$expected" ]] ||
    fail "include/ is not the public headers (< missing, > not public): $(diff <(echo "$expected") <(echo "$installed") | grep '^[<>]' | tr '\n' ' ')"
# Each header alone, as an embedder may include it: a private include (or a
# missing one) fails here. The C header through the C compiler as well.
for h in $expected; do
    echo "#include <$h>" >"$work/header.cpp"
    extra=()
    [[ $h != phongrast/mpi_render.h ]] || extra=("${mpi_includes[@]}") # it includes <mpi.h>
    "$cxx" -std=c++20 -fsyntax-only -I"$prefix/include" "${extra[@]}" "$work/header.cpp" 2>"$work/header.log" ||
        { cat "$work/header.log" >&2; fail "$h does not compile on its own against the prefix"; }
done
echo "#include <phongrast/phongrast_c.h>" >"$work/header.c"
"$cc" -std=c11 -Wall -Wextra -Wpedantic -Werror -fsyntax-only -I"$prefix/include" "$work/header.c" ||
    fail "phongrast/phongrast_c.h does not compile as C11"

step="checking the installed libraries"
lib=$prefix/$libdir
libraries=(phongrast phongrast_io phongrast_pick)
[[ $mpi == 0 ]] || libraries+=(phongrast_mpi)
for name in "${libraries[@]}"; do
    if [[ $shared == 1 ]]; then
        [[ -f $lib/lib$name.so.$version ]] || fail "$lib/lib$name.so.$version is missing"
        soname=$(readelf -d "$lib/lib$name.so" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
        [[ $soname == "lib$name.so.${version%.*}" ]] || fail "lib$name.so has soname '$soname', not lib$name.so.${version%.*}"
        [[ ! -e $lib/lib$name.a ]] || fail "a shared build installed lib$name.a"
    else
        [[ -f $lib/lib$name.a ]] || fail "$lib/lib$name.a is missing"
        [[ ! -e $lib/lib$name.so ]] || fail "a static build installed lib$name.so"
    fi
done
for f in cmake/phongrast/phongrastConfig.cmake cmake/phongrast/phongrastConfigVersion.cmake \
         cmake/phongrast/phongrastTargets.cmake pkgconfig/phongrast.pc pkgconfig/phongrast-io.pc \
         pkgconfig/phongrast-pick.pc; do
    [[ -f $lib/$f ]] || fail "$lib/$f is missing"
done
if [[ $mpi == 1 ]]; then
    [[ -f $lib/cmake/phongrast/phongrastMpiTargets.cmake ]] || fail "$lib/cmake/phongrast/phongrastMpiTargets.cmake is missing"
    [[ -x $prefix/bin/phongrast-mpi ]] || fail "$prefix/bin/phongrast-mpi is missing"
    # A singleton (no mpirun) prints the usage: its libraries come from the prefix.
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "$prefix/bin/phongrast-mpi" --help >"$work/mpi_help.txt" 2>&1 ||
        fail "$prefix/bin/phongrast-mpi --help failed: $(cat "$work/mpi_help.txt")"
    grep -q "mpirun -np P phongrast-mpi" "$work/mpi_help.txt" || fail "phongrast-mpi --help printed no usage"
    if [[ $shared == 1 ]]; then
        loaded=$(ldd "$prefix/bin/phongrast-mpi")
        found=$(sed -n "s|.*libphongrast_mpi.so.${version%.*} => \([^ ]*\) .*|\1|p" <<<"$loaded")
        [[ -n $found && $(realpath "$found") == "$(realpath "$lib/libphongrast_mpi.so.${version%.*}")" ]] ||
            fail "phongrast-mpi does not load the prefix's libphongrast_mpi: $(grep phongrast <<<"$loaded")"
    fi
else
    [[ ! -e $prefix/bin/phongrast-mpi && ! -e $lib/cmake/phongrast/phongrastMpiTargets.cmake ]] ||
        fail "a build without MPI installed phongrast-mpi or phongrastMpiTargets.cmake"
fi
# The command line finds its libraries from the prefix (its rpath).
"$prefix/bin/phongrast" --version >"$work/version.txt" 2>&1 || fail "$prefix/bin/phongrast --version failed: $(cat "$work/version.txt")"
grep -q "$version" "$work/version.txt" || fail "phongrast --version says '$(cat "$work/version.txt")', not $version"
# PNG needs nothing more; the other formats go through OpenImageIO, which a
# shared build opens from its module beside libphongrast_io.
if [[ $shared == 1 ]]; then
    [[ -f $lib/phongrast_modules/phongrast_oiio.so ]] || fail "$lib/phongrast_modules/phongrast_oiio.so is missing"
fi
for image in frame.png frame.tif; do
    "$prefix/bin/phongrast" render quads:1 --size 32x24 -o "$work/$image" >"$work/render.txt" 2>&1 ||
        fail "the installed phongrast cannot write $image: $(cat "$work/render.txt")"
    [[ -s $work/$image ]] || fail "the installed phongrast wrote no $image"
done

# Each example as its own CMake project against the prefix, run, its PPM
# checked (header and size of a 320x240 frame).
for example in embed_cpp embed_c; do
    step="building examples/$example against the CMake package"
    logged "$work/$example.configure.log" cmake -S "$source/examples/$example" -B "$work/$example" -G "$generator" \
        -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx"
    logged "$work/$example.build.log" cmake --build "$work/$example"
    step="running examples/$example"
    "$work/$example/$example" "$work/$example.ppm" || fail "$example exited with status $?"
    [[ $(head -c 15 "$work/$example.ppm" | tr '\n' ' ') == "P6 320 240 255 " ]] || fail "$example.ppm has no 320x240 PPM header"
    [[ $(stat -c %s "$work/$example.ppm") -eq $((15 + 320 * 240 * 3)) ]] || fail "$example.ppm has the wrong size"
done

# The package's mpi component: an embedder's MPI program against
# phongrast::mpi, run as a singleton (one rank) and under mpirun on two.
if [[ $mpi == 1 ]]; then
    step="building an MPI program against the package's mpi component"
    mkdir -p "$work/embed_mpi_src"
    cat >"$work/embed_mpi_src/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(embed_mpi LANGUAGES CXX)
find_package(phongrast CONFIG REQUIRED COMPONENTS mpi)
if(NOT TARGET phongrast::mpi OR NOT phongrast_mpi_FOUND)
  message(FATAL_ERROR "find_package(phongrast COMPONENTS mpi) gave no phongrast::mpi")
endif()
add_executable(embed_mpi main.cpp)
target_compile_features(embed_mpi PRIVATE cxx_std_20)
target_link_libraries(embed_mpi PRIVATE phongrast::mpi)
CMAKE
    cat >"$work/embed_mpi_src/main.cpp" <<'CPP'
// Renders sphere:2000 on every rank's share and checks rank 0's frame has pixels.
#include <phongrast/load_scene.h>
#include <phongrast/mpi_render.h>
#include <cstdio>
#include <vector>
int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    phongrast::RenderOptions options;
    options.width = 64;
    options.height = 48;
    const phongrast::mpi::SceneShare share = phongrast::mpi::loadShare("sphere:2000", 64, 48, {}, rank, ranks);
    std::vector<std::uint32_t> color(64 * 48, 0);
    phongrast::RenderTarget target;
    target.color = {color.data(), 4 * 64, 4 * color.size()};
    phongrast::mpi::PlaneRequest wanted;
    int status = 0;
    {
        phongrast::mpi::DistributedRenderer renderer(MPI_COMM_WORLD, options);
        renderer.render(share, wanted, target);
    }
    if (rank == 0) {
        std::size_t lit = 0;
        for (std::uint32_t c : color) lit += (c & 0xffffffu) != 0;
        std::printf("embed_mpi: %d ranks, %zu lit pixels\n", ranks, lit);
        status = lit > 100 ? 0 : 1;
    }
    MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
    MPI_Finalize();
    return status;
}
CPP
    logged "$work/embed_mpi.configure.log" cmake -S "$work/embed_mpi_src" -B "$work/embed_mpi" -G "$generator" \
        -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx"
    logged "$work/embed_mpi.build.log" cmake --build "$work/embed_mpi"
    step="running the MPI program built against the package"
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    logged "$work/embed_mpi.run1.log" "$work/embed_mpi/embed_mpi"
    mpiexec=$(cache MPIEXEC_EXECUTABLE)
    oversubscribe=()
    "$mpiexec" --version 2>/dev/null | grep -q "Open MPI\|OpenRTE" && oversubscribe=(--oversubscribe) # more ranks than cores
    logged "$work/embed_mpi.run2.log" timeout 120 "$mpiexec" "${oversubscribe[@]}" -np 2 "$work/embed_mpi/embed_mpi"
    grep -q "embed_mpi: 2 ranks" "$work/embed_mpi.run2.log" || fail "embed_mpi under mpirun -np 2: $(cat "$work/embed_mpi.run2.log")"
fi

step="building examples/embed_c through pkg-config"
export PKG_CONFIG_PATH=$lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}
static=()
[[ $shared == 1 ]] || static=(--static)
pc_include=$(pkg-config --variable=includedir phongrast)
[[ $(realpath "$pc_include") == "$(realpath "$prefix/include")" ]] || fail "phongrast.pc names includedir $pc_include, not the prefix's"
# shellcheck disable=SC2046 # the flags are words
"$cc" -std=c11 -Wall -Wextra -Wpedantic -o "$work/embed_c_pkgconfig" "$source/examples/embed_c/main.c" \
    $(pkg-config "${static[@]}" --cflags --libs phongrast) -lm -Wl,-rpath,"$lib" 2>"$work/pkgconfig.log" ||
    { cat "$work/pkgconfig.log" >&2; fail "cc with pkg-config's flags failed"; }
step="running examples/embed_c built through pkg-config"
"$work/embed_c_pkgconfig" || fail "embed_c (pkg-config) exited with status $?"
if [[ $shared == 1 ]]; then
    # Not `ldd | grep -q`: grep leaving early can kill ldd by SIGPIPE, which
    # pipefail turns into a failure.
    loaded=$(ldd "$work/embed_c_pkgconfig")
    [[ $loaded == *"libphongrast.so.${version%.*} => $lib/"* ]] ||
        fail "embed_c (pkg-config) does not load the prefix's libphongrast: $(grep phongrast <<<"$loaded")"
fi

# phongrast's headers leave GLM's configuration to the embedder: colour
# swizzles (.r, .g, ...) that GLM_FORCE_XYZW_ONLY would remove still exist.
step="compiling an embedder's glm::vec4::r beside <phongrast/phongrast.h>"
cat >"$work/rgba.cpp" <<'CPP'
#include <phongrast/phongrast.h>
int main() { glm::vec4 c(0.25f, 0.5f, 0.75f, 1.0f); return c.r == 0.25f && c.a == 1.0f ? 0 : 1; }
CPP
# shellcheck disable=SC2046
"$cxx" -std=c++20 $(pkg-config --cflags phongrast) -o "$work/rgba" "$work/rgba.cpp" 2>"$work/rgba.log" ||
    { cat "$work/rgba.log" >&2; fail "it does not compile"; }
"$work/rgba" || fail "glm::vec4::r did not read the first component"

# As a subproject, phongrast builds neither tests nor benchmarks (GTest and
# Google Benchmark are made unfindable: requiring either fails the configure)
# and leaves the parent's build type alone: unset stays unset, Debug stays
# Debug. Configuring is enough to see that.
mkdir -p "$work/parent"
cat >"$work/parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(parent LANGUAGES C CXX)
add_subdirectory("$source" phongrast)
foreach(option PHONGRAST_TESTS PHONGRAST_BENCH)
  if(\${option})
    message(FATAL_ERROR "\${option} is ON in a subproject")
  endif()
endforeach()
if(TARGET phongrast_tests OR NOT TARGET phongrast::phongrast OR NOT TARGET phongrast::pick)
  message(FATAL_ERROR "the subproject's targets are not those of a library")
endif()
file(WRITE "\${CMAKE_BINARY_DIR}/build_type.txt" "[\${CMAKE_BUILD_TYPE}]")
CMAKE
for given in "" Debug; do
    step="configuring a parent project that adds phongrast by add_subdirectory (build type '${given}')"
    logged "$work/parent-$given.log" cmake -S "$work/parent" -B "$work/parent-build-$given" -G "$generator" \
        -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON \
        -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON ${given:+-DCMAKE_BUILD_TYPE=$given}
    [[ $(cat "$work/parent-build-$given/build_type.txt") == "[$given]" ]] ||
        fail "the parent's CMAKE_BUILD_TYPE became $(cat "$work/parent-build-$given/build_type.txt")"
    cached=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$work/parent-build-$given/CMakeCache.txt")
    [[ $cached == "$given" ]] || fail "the parent's cached CMAKE_BUILD_TYPE is '$cached', not '$given'"
done

kind=static
[[ $shared == 0 ]] || kind=shared
echo "check_install: $kind phongrast $version: installed tree, both examples (CMake), embed_c (pkg-config), glm::vec4::r and add_subdirectory all as expected"
