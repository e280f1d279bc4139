#define CATCH_CONFIG_MAIN
#define CATCH_CONFIG_CONSOLE_WIDTH 200  // keep the measured numbers in INFO messages on one line
#include <catch2/catch.hpp>
