# Cross build for the UAV's arm64 computer on a Debian amd64 machine with multiarch packages
# (docs/onboard.md): crossbuild-essential-arm64 for the compiler, the :arm64 development packages beside the
# amd64 ones, and qemu-user-static to run the tests. Used by `scripts/test.sh arm64`.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
# GCC fuses a * b + c into one FMA instruction on aarch64 by default (x86-64's baseline has no FMA, so it
# never does there): off, so that autoland's own arithmetic rounds as on x86-64 (docs/onboard.md).
set(CMAKE_CXX_FLAGS_INIT "-ffp-contract=off")
# Only the arm64 libraries and packages; headers shared by both architectures stay visible.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
# ctest (and gtest_discover_tests) run every test binary under user-mode emulation, with OpenCV on one
# thread: oneTBB (its parallel backend) hangs under qemu-user 7.2 (libautoland/testing/src/opencv_threads.cpp).
# The stream's long-flight test runs 5,000 frames instead of 100,000 under emulation (about 20 times slower),
# and its steady-state test 4 laps of its flight instead of 20; AUTOLAND_TEST_EMULATED tells the tests with a sweep of
# views which they may thin (the noise-aware roof test: its nadir views alone, 12 minutes each k before; the fast
# costmaps tests: every second view).
set(CMAKE_CROSSCOMPILING_EMULATOR env AUTOLAND_TEST_OPENCV_THREADS=0 AUTOLAND_STREAM_TEST_FRAMES=5000
    AUTOLAND_STREAM_TEST_LAPS=4 AUTOLAND_TEST_EMULATED=1
    qemu-aarch64-static -L /usr/aarch64-linux-gnu)
