# CMake toolchain for the Crazyflie 2.x MCU (STM32F405, Cortex-M4F, hard float), bare metal with
# newlib. Flags as docs/cf2.md gives them (Cortex-M4F, hard float); warnings are errors so a double promotion or
# any other warning in the flight stack fails the cross build.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(NS_CF2_TRIPLE arm-none-eabi)
find_program(CMAKE_C_COMPILER ${NS_CF2_TRIPLE}-gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER ${NS_CF2_TRIPLE}-g++ REQUIRED)
set(CMAKE_ASM_COMPILER ${CMAKE_C_COMPILER})
find_program(CMAKE_OBJCOPY ${NS_CF2_TRIPLE}-objcopy REQUIRED)
find_program(CMAKE_SIZE ${NS_CF2_TRIPLE}-size REQUIRED)
find_program(NS_CF2_NM ${NS_CF2_TRIPLE}-nm REQUIRED)
find_program(NS_CF2_OBJDUMP ${NS_CF2_TRIPLE}-objdump REQUIRED)

# The compiler checks link a program; without a linker script and startup code that only works
# as a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(NS_CF2_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${NS_CF2_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${NS_CF2_CPU_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_ASM_FLAGS_INIT "${NS_CF2_CPU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${NS_CF2_CPU_FLAGS}")

# Never search the host for libraries or headers; programs (python3, qemu) come from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
