// The single Catch2 main of the test executable (Catch2 v2, Debian's single header).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
