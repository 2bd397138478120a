# Cross-compiling for an arm64 robot PC with Debian's g++-aarch64-linux-gnu. Tests run under
# qemu-aarch64 (user-mode emulation) with the cross toolchain's libraries as its root.
#   cmake -S . -B build-aarch64 -DCMAKE_TOOLCHAIN_FILE=tools/cross/aarch64-linux-gnu.cmake
# Another target (armhf, riscv64, ...) is a copy of this file with its triplet and qemu name.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(PACT_CROSS_TRIPLET aarch64-linux-gnu)
set(PACT_CROSS_QEMU qemu-aarch64)

set(CMAKE_C_COMPILER ${PACT_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${PACT_CROSS_TRIPLET}-g++)
set(CMAKE_FIND_ROOT_PATH /usr/${PACT_CROSS_TRIPLET})
# Programs are the host's; libraries only the target's. Eigen is header-only and
# architecture-independent, so packages and headers may come from the host's /usr too.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)

set(CMAKE_CROSSCOMPILING_EMULATOR ${PACT_CROSS_QEMU};-L;/usr/${PACT_CROSS_TRIPLET})
set(PACT_CROSS_MACHINE AArch64)
